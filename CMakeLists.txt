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
option(HERNAV_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies the sanitizers)" OFF)
option(HERNAV_PYTHON "Build the Python extension of python/ (nanobind; needs Python's headers)" OFF)

# The module libraries are linked into the Python extension too, a shared object, so they are
# compiled as position-independent code in every build (one set of objects for both).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(HernavWarnings)
include(HernavSanitizers)
include(HernavDependencies)
include(HernavPch)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # ccache caches sources compiled with a precompiled header only with these sloppiness settings
  # (its manual, "Precompiled headers"; cmake/HernavPch.cmake).
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_COMMAND}" -E env CCACHE_SLOPPINESS=pch_defines,time_macros
      "${CCACHE_PROGRAM}")
endif()

if(HERNAV_NATIVE)
  add_compile_options($<$<CONFIG:Release>:-march=native>)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# One library per module, each linking only the modules below it (docs/architecture.md).
include(HernavModules)
hernav_module(core)
target_compile_definitions(hernav_core PUBLIC
  HERNAV_VERSION="${PROJECT_VERSION}"
  HERNAV_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  EIGEN_NO_DEBUG
  EIGEN_DONT_PARALLELIZE)  # our OpenMP splits the work; see include/hernav/nn/gemm.hpp
target_link_libraries(hernav_core PUBLIC hernav::deps)
# The revision the binary is built from, refreshed at every build (cmake/HernavRevision.cmake).
set(HERNAV_REVISION_FILE "${CMAKE_BINARY_DIR}/generated/source_revision.inc")
add_custom_target(hernav_revision
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}" -DOUT="${HERNAV_REVISION_FILE}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/HernavRevision.cmake"
  BYPRODUCTS "${HERNAV_REVISION_FILE}"
  COMMENT "source revision")
add_dependencies(hernav_core hernav_revision)
set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/src/core/source_revision.cpp" PROPERTIES
  OBJECT_DEPENDS "${HERNAV_REVISION_FILE}")
target_include_directories(hernav_core PRIVATE "${CMAKE_BINARY_DIR}/generated")
hernav_module(sim      DEPS core)
hernav_module(scenegen DEPS core sim)
hernav_module(task     DEPS core sim)
hernav_module(nn       DEPS core)
target_link_libraries(hernav_nn PRIVATE hernav_dnnl)  # only nn's sources include oneDNN
# GCC 12 reports a false "maybe uninitialized" inside Eigen's AVX-512 GEMM packing
# (_mm256_undefined_pd), which nn's kernels instantiate; clang has no such warning.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hernav_nn PRIVATE -Wno-maybe-uninitialized)
endif()
hernav_module(plot     DEPS core)
hernav_module(ae       DEPS nn sim scenegen task plot)
hernav_module(rl       DEPS nn sim ae task plot)
hernav_module(pipeline DEPS core sim scenegen task nn ae rl plot)
hernav_module(exp      DEPS pipeline)
# CLI11 is header-only: its inline code is compiled once per unity batch of the command line's
# sources (hernav_module), on top of its own precompiled header.
hernav_module(cli      DEPS pipeline exp PCH <CLI/CLI.hpp>)

add_executable(hernav apps/hernav.cpp)
hernav_enable_warnings(hernav)
target_link_libraries(hernav PRIVATE hernav_cli)
set_target_properties(hernav PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if(HERNAV_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HERNAV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(HERNAV_PYTHON)
  add_subdirectory(python)
endif()

# `package:` paths in scenes (docs/scenes.md) ask the Python the build was configured with for a
# package's folder, unless $HERNAV_PYTHON names another. Defined on the one source that reads it
# (it skips the precompiled header, built without the definition, and core's unity batches), so a
# new Python rebuilds one file.
set(python_package_source "${CMAKE_CURRENT_SOURCE_DIR}/src/core/python_package.cpp")
set_source_files_properties("${python_package_source}" PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                            SKIP_UNITY_BUILD_INCLUSION ON)
if(Python_EXECUTABLE)
  set_property(SOURCE "${python_package_source}" APPEND PROPERTY COMPILE_DEFINITIONS
               "HERNAV_BUILD_PYTHON=\"${Python_EXECUTABLE}\"")
endif()
