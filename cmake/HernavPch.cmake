# Precompiled headers: the standard and third-party headers that most of our sources parse again
# and again (Eigen, yaml-cpp through config_schema.hpp, GoogleTest in the tests, CLI11 in the
# command line). Parsing them was about a third of a clean build's time on 2 cores. One header
# is precompiled for the libraries, one for the command line and one for the tests; every other
# target reuses its group's (REUSE_FROM), so the build compiles three headers, not twenty.
# -DHERNAV_PCH=OFF builds without them (the sources include what they use, so they compile alike).
option(HERNAV_PCH "Precompile the common standard and third-party headers" ON)

set(HERNAV_PCH_LIBRARY_HEADERS <algorithm> <cmath> <cstdint> <filesystem> <memory> <string> <vector>
    <Eigen/Core> <yaml-cpp/yaml.h>)

# hernav_precompile(target [REUSE_FROM other] [HEADERS h ...]): `target` precompiles the library
# headers and HEADERS, or reuses `other`'s precompiled header.
function(hernav_precompile target)
  if(NOT HERNAV_PCH)
    return()
  endif()
  cmake_parse_arguments(PCH "" "REUSE_FROM" "HEADERS" ${ARGN})
  if(PCH_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${PCH_REUSE_FROM})
  else()
    target_precompile_headers(${target} PRIVATE ${HERNAV_PCH_LIBRARY_HEADERS} ${PCH_HEADERS})
  endif()
endfunction()
