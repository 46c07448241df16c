cmake_minimum_required(VERSION 3.22)
project(hernav VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HERNAV_NATIVE "Optimise for this machine's CPU (-march=native); turn off for portable binaries" ON)
option(HERNAV_MPI "Build data-parallel training with Open MPI" OFF)
option(HERNAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HERNAV_TESTS "Build the GoogleTest suites" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(HernavWarnings)
include(HernavSanitizers)
include(HernavDependencies)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(HERNAV_NATIVE)
  add_compile_options($<$<CONFIG:Release>:-march=native>)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# One static library with all the code; modules are folders, each depending only downward
# (core <- sim, nn <- ae <- rl <- report/app). New files are picked up by the globs.
file(GLOB_RECURSE HERNAV_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(hernav_lib STATIC ${HERNAV_SOURCES})
set_target_properties(hernav_lib PROPERTIES OUTPUT_NAME hernav)
target_include_directories(hernav_lib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_compile_definitions(hernav_lib PUBLIC
  HERNAV_VERSION="${PROJECT_VERSION}"
  HERNAV_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  EIGEN_NO_DEBUG
  EIGEN_DONT_PARALLELIZE)  # our OpenMP splits the work; see include/hernav/nn/gemm.hpp
hernav_enable_warnings(hernav_lib)
target_link_libraries(hernav_lib PUBLIC hernav::deps)

add_executable(hernav apps/hernav.cpp)
hernav_enable_warnings(hernav)
target_link_libraries(hernav PRIVATE hernav_lib)
set_target_properties(hernav PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if(HERNAV_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
