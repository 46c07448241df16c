# Finds every dependency and says which Debian package to install when one is missing.
# `scripts/install-deps.sh` installs them all.
include(FindPackageHandleStandardArgs)
find_package(PkgConfig QUIET)

function(hernav_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "hernav needs ${what}: install the Debian package '${package}' "
                        "(or run scripts/install-deps.sh)")
  endif()
endfunction()

find_package(Eigen3 3.4 QUIET NO_MODULE)
hernav_require(Eigen3_FOUND "Eigen 3.4" libeigen3-dev)

find_package(yaml-cpp QUIET)
hernav_require(yaml-cpp_FOUND "yaml-cpp" libyaml-cpp-dev)

find_package(CLI11 QUIET CONFIG)
hernav_require(CLI11_FOUND "CLI11" libcli11-dev)

find_package(assimp QUIET)
hernav_require(assimp_FOUND "assimp" libassimp-dev)

# OpenCV: the three modules hernav uses. Debian ships OpenCV's CMake config only in
# libopencv-dev, which pulls in every module and what they need (VTK, Qt, FFmpeg: 187 of a bare
# Debian 12's 587 packages for make deps, 568 MB), so each module's library and header are found
# directly, as oneDNN's are below.
set(OpenCV_LIBS "")
set(OpenCV_INCLUDE_DIRS "")
foreach(module core imgproc imgcodecs)
  find_library(OPENCV_${module}_LIBRARY opencv_${module})
  find_path(OPENCV_${module}_INCLUDE_DIR opencv2/${module}.hpp PATH_SUFFIXES opencv4)
  hernav_require(OPENCV_${module}_LIBRARY "OpenCV's ${module} module" libopencv-${module}-dev)
  hernav_require(OPENCV_${module}_INCLUDE_DIR "OpenCV's ${module} headers" libopencv-${module}-dev)
  list(APPEND OpenCV_LIBS "${OPENCV_${module}_LIBRARY}")
  list(APPEND OpenCV_INCLUDE_DIRS "${OPENCV_${module}_INCLUDE_DIR}")
endforeach()
list(REMOVE_DUPLICATES OpenCV_INCLUDE_DIRS)

find_package(ZLIB QUIET)
hernav_require(ZLIB_FOUND "zlib" zlib1g-dev)

find_package(OpenMP QUIET COMPONENTS CXX)
hernav_require(OpenMP_CXX_FOUND "OpenMP (comes with g++; libgomp)" libgomp1)

if(NOT PkgConfig_FOUND)
  message(FATAL_ERROR "hernav needs pkg-config to find Bullet: install the Debian package 'pkg-config'")
endif()
pkg_check_modules(BULLET QUIET IMPORTED_TARGET bullet)
hernav_require(BULLET_FOUND "Bullet" libbullet-dev)

# oneDNN runs the bf16 kernels (AMX, AVX512-BF16; nn/precision.hpp). Its CMake config insists on OpenCL's development files for a GPU runtime we do not use, so the
# library and header are found directly.
find_library(DNNL_LIBRARY dnnl)
find_path(DNNL_INCLUDE_DIR oneapi/dnnl/dnnl.hpp)
hernav_require(DNNL_LIBRARY "oneDNN" libdnnl-dev)
hernav_require(DNNL_INCLUDE_DIR "oneDNN's headers" libdnnl-dev)
add_library(hernav_dnnl INTERFACE)
target_link_libraries(hernav_dnnl INTERFACE "${DNNL_LIBRARY}")
target_include_directories(hernav_dnnl SYSTEM INTERFACE "${DNNL_INCLUDE_DIR}")

set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL QUIET COMPONENTS OpenGL EGL)
hernav_require(OpenGL_EGL_FOUND "EGL (glvnd)" libegl-dev)
hernav_require(OpenGL_OpenGL_FOUND "OpenGL (glvnd)" libopengl-dev)

set(HERNAV_HAVE_MPI OFF)
if(HERNAV_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
  hernav_require(MPI_CXX_FOUND "Open MPI (-DHERNAV_MPI=ON)" "libopenmpi-dev openmpi-bin")
  set(HERNAV_HAVE_MPI ON)
endif()

add_library(hernav_deps INTERFACE)
add_library(hernav::deps ALIAS hernav_deps)
target_link_libraries(hernav_deps INTERFACE
  Eigen3::Eigen yaml-cpp CLI11::CLI11 assimp::assimp ${OpenCV_LIBS} ZLIB::ZLIB OpenMP::OpenMP_CXX
  PkgConfig::BULLET OpenGL::EGL OpenGL::OpenGL)
target_include_directories(hernav_deps SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
if(HERNAV_HAVE_MPI)
  target_link_libraries(hernav_deps INTERFACE MPI::MPI_CXX)
  target_compile_definitions(hernav_deps INTERFACE HERNAV_HAVE_MPI=1)
endif()
