# One GoogleTest program per module (tests/<module>/*.cpp); ctest runs each test case on its own.
find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "hernav's tests need GoogleTest: install the Debian package 'libgtest-dev'")
endif()
include(GoogleTest)

# `learning` holds the small runs that must learn: the slowest, so CI's sanitizer pass leaves them
# out (ctest -LE learning).
foreach(module core sim nn ae rl report exp app learning)
  file(GLOB module_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp")
  if(module_tests)
    add_executable(test_${module} ${module_tests} ${CMAKE_CURRENT_SOURCE_DIR}/support/float_mode_init.cpp)
    hernav_enable_warnings(test_${module})
    target_link_libraries(test_${module} PRIVATE hernav_lib GTest::gtest_main)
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

# Data-parallel training under `mpirun -np 2` on this machine (label mpi; the learning run also
# carries `learning`). Added only to an MPI build with an mpirun; otherwise skipped with a note.
if(HERNAV_HAVE_MPI)
  find_program(HERNAV_MPIRUN NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
endif()
if(HERNAV_HAVE_MPI AND HERNAV_MPIRUN)
  file(GLOB mpi_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp")
  add_executable(test_mpi ${mpi_tests} ${CMAKE_CURRENT_SOURCE_DIR}/support/float_mode_init.cpp)
  hernav_enable_warnings(test_mpi)
  target_link_libraries(test_mpi PRIVATE hernav_lib GTest::gtest)
  target_compile_definitions(test_mpi PRIVATE HERNAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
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
elseif(HERNAV_MPI)
  message(STATUS "hernav: no mpirun found; the MPI tests are skipped (install the Debian package openmpi-bin)")
else()
  message(STATUS "hernav: built without MPI (-DHERNAV_MPI=ON adds them); the MPI tests are skipped")
endif()
