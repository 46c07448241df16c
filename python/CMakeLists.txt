# The Python package: the extension hernav._hernav (nanobind) over the pipeline module, and the
# pure-Python Gymnasium classes of python/hernav. Two ways in:
#  - pip install . (scikit-build-core, SKBUILD set): the wheel gets the extension, the Python
#    files, and the bundled configs and scenes under hernav/data;
#  - a CMake build with -DHERNAV_PYTHON=ON (make test): <build>/python/hernav holds links to the
#    Python files beside the extension, so PYTHONPATH=<build>/python imports it in place, and
#    ctest runs python/tests with pytest.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_DIR)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE nanobind_missing)
  if(nanobind_missing)
    message(FATAL_ERROR "HERNAV_PYTHON needs nanobind for ${Python_EXECUTABLE}: pip install nanobind "
                        "(scripts/python-env.sh makes a virtual environment with it)")
  endif()
endif()
find_package(nanobind CONFIG REQUIRED)

file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
nanobind_add_module(_hernav NB_STATIC ${sources})
target_link_libraries(_hernav PRIVATE hernav_pipeline)
# hernav's warnings but -Wshadow, which nanobind's headers do not pass.
target_compile_options(_hernav PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

if(SKBUILD)
  install(TARGETS _hernav LIBRARY DESTINATION hernav)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/configs" "${PROJECT_SOURCE_DIR}/scenes" DESTINATION hernav/data)
else()
  set(package "${CMAKE_BINARY_DIR}/python/hernav")
  file(MAKE_DIRECTORY "${package}")
  set_target_properties(_hernav PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${package}")
  file(GLOB python_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/hernav/*.py")
  foreach(file IN LISTS python_files)
    get_filename_component(name "${file}" NAME)
    file(CREATE_LINK "${file}" "${package}/${name}" SYMBOLIC)
  endforeach()
  if(HERNAV_TESTS)
    # One ctest entry for the pytest suite (label python); it runs on one OpenMP thread like the
    # C++ tests, and finds the binary for the run folders its fixtures train. The tests marked
    # sb3 need PyTorch and run in an environment of their own (`make test-sb3`).
    add_test(NAME python.pytest
             COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider -m "not sb3"
                     "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 900
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;OMP_NUM_THREADS=1;HERNAV_BINARY=$<TARGET_FILE:hernav>")
  endif()
endif()
