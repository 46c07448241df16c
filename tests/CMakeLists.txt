# One GoogleTest program per module (tests/<module>/*.cpp); ctest runs each test case on its own.
find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "hernav's tests need GoogleTest: install the Debian package 'libgtest-dev'")
endif()
include(GoogleTest)

# Each test program links the module it tests, or the one above it that its tests need (the
# autoencoder's tests read the pipeline's config), and sees only what that module sees.
# `learning` holds the small runs that must learn: the slowest, so CI's sanitizer pass leaves them
# out (ctest -LE learning).
set(test_links core=core sim=sim scenegen=scenegen task=task nn=ae plot=plot ae=pipeline rl=rl
               pipeline=pipeline exp=exp cli=cli learning=rl)
foreach(entry IN LISTS test_links)
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 module)
  list(GET pair 1 library)
  file(GLOB module_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp")
  if(module_tests)
    add_executable(test_${module} ${module_tests} ${CMAKE_CURRENT_SOURCE_DIR}/support/float_mode_init.cpp)
    hernav_enable_warnings(test_${module})
    # Unity batches: GoogleTest's and the fixtures' inline code compiled once per batch of six
    # files, not per file; so a helper's name must be unique within its test program.
    set_target_properties(test_${module} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
    # The first test program precompiles GoogleTest with the common headers, the rest reuse it.
    if(NOT hernav_test_pch)
      set(hernav_test_pch test_${module})
      hernav_precompile(test_${module} HEADERS <gtest/gtest.h>)
    else()
      hernav_precompile(test_${module} REUSE_FROM ${hernav_test_pch})
    endif()
    target_link_libraries(test_${module} PRIVATE hernav_${library} GTest::gtest_main)
    target_compile_definitions(test_${module} PRIVATE
      HERNAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
      HERNAV_BINARY="$<TARGET_FILE:hernav>"
      HERNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(test_${module} hernav)
    # `ctest -j N` runs N tests at once, so each gets one OpenMP thread: two-thread tests side by
    # side on two cores spin at every barrier and ran 10-90x slower (a 6 s learning test took 600 s
    # in CI). Tests that need more threads ask for them (num_threads, or a config's `threads`).
    gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 120
                         PROPERTIES LABELS ${module} TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)
  endif()
endforeach()
# The generator's parts are private to scenegen; its tests look at them.
target_include_directories(test_scenegen PRIVATE "${PROJECT_SOURCE_DIR}/src/scenegen")

# The module boundaries hold: a source of a module that includes a header of rl does not compile
# with the module's include view, while one that includes core's does (so the failure is the
# boundary's). architecture/<module>_includes_{core,rl}.cpp are the probes; they include only
# headers that need no third-party include path, and the rl one names the header it includes.
function(hernav_boundary_probes module rl_header)
  set(flags -std=c++20 -fsyntax-only -I "${CMAKE_BINARY_DIR}/include-views/${module}")
  set(probes "${CMAKE_CURRENT_SOURCE_DIR}/architecture/${module}_includes")
  add_test(NAME architecture.${module}_sees_core COMMAND ${CMAKE_CXX_COMPILER} ${flags} "${probes}_core.cpp")
  add_test(NAME architecture.${module}_cannot_include_rl COMMAND ${CMAKE_CXX_COMPILER} ${flags} "${probes}_rl.cpp")
  set_tests_properties(architecture.${module}_sees_core PROPERTIES LABELS architecture)
  set_tests_properties(architecture.${module}_cannot_include_rl PROPERTIES LABELS architecture
                       PASS_REGULAR_EXPRESSION "${rl_header}: No such file or directory")
endfunction()
hernav_boundary_probes(sim hernav/rl/agent.hpp)
hernav_boundary_probes(task hernav/rl/replay.hpp)  # task lies between sim and rl

# Data-parallel training under `mpirun -np 2` on this machine (label mpi; the learning run also
# carries `learning`). Added only to an MPI build with an mpirun; otherwise skipped with a note.
if(HERNAV_HAVE_MPI)
  find_program(HERNAV_MPIRUN NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
endif()
if(HERNAV_HAVE_MPI AND HERNAV_MPIRUN)
  file(GLOB mpi_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp")
  add_executable(test_mpi ${mpi_tests} ${CMAKE_CURRENT_SOURCE_DIR}/support/float_mode_init.cpp)
  hernav_enable_warnings(test_mpi)
  hernav_precompile(test_mpi REUSE_FROM ${hernav_test_pch})
  target_link_libraries(test_mpi PRIVATE hernav_rl GTest::gtest)
  # The same definitions as the other test programs, so that it can reuse their precompiled header.
  target_compile_definitions(test_mpi PRIVATE HERNAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                             HERNAV_BINARY="$<TARGET_FILE:hernav>" HERNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Open MPI refuses to start as root without --allow-run-as-root (CI runs as root); two ranks on
  # a 2-core machine, one thread each.
  set(mpirun_args -np 2 --oversubscribe -x OMP_NUM_THREADS=1)
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(uid STREQUAL "0")
    list(APPEND mpirun_args --allow-run-as-root)
  endif()
  add_test(NAME mpi.training COMMAND ${HERNAV_MPIRUN} ${mpirun_args} $<TARGET_FILE:test_mpi>
                                     --gtest_filter=MpiTraining.*)
  set_tests_properties(mpi.training PROPERTIES LABELS mpi TIMEOUT 600)
  add_test(NAME mpi.learning COMMAND ${HERNAV_MPIRUN} ${mpirun_args} $<TARGET_FILE:test_mpi>
                                     --gtest_filter=MpiLearning.*)
  set_tests_properties(mpi.learning PROPERTIES LABELS "mpi;learning" TIMEOUT 600)
  # `mpirun -np 2 hernav experiment`: one shard per rank (the test launches mpirun itself).
  list(JOIN mpirun_args " " mpirun_line)
  add_test(NAME mpi.experiment_shards COMMAND $<TARGET_FILE:test_exp> --gtest_filter=ExperimentMpi.*)
  set_tests_properties(mpi.experiment_shards PROPERTIES LABELS mpi TIMEOUT 600
                       ENVIRONMENT "HERNAV_MPIRUN_COMMAND=${HERNAV_MPIRUN} ${mpirun_line}")
elseif(HERNAV_MPI)
  message(STATUS "hernav: no mpirun found; the MPI tests are skipped (install the Debian package openmpi-bin)")
else()
  message(STATUS "hernav: built without MPI (-DHERNAV_MPI=ON adds them); the MPI tests are skipped")
endif()
