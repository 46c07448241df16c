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
    add_executable(test_${module} ${module_tests})
    hernav_enable_warnings(test_${module})
    target_link_libraries(test_${module} PRIVATE hernav_lib GTest::gtest_main)
    target_compile_definitions(test_${module} PRIVATE
      HERNAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
      HERNAV_BINARY="$<TARGET_FILE:hernav>"
      HERNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(test_${module} hernav)
    gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS ${module} TIMEOUT 600)
  endif()
endforeach()
