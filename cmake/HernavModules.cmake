# One static library per module, hernav_<name>, from src/<name>/*.cpp. A module links only the
# modules it names, and it compiles against an include view of its own:
#   <build>/include-views/<name>/hernav/<m> -> include/hernav/<m>
# for itself and every module below it, and for nothing else. An include of a module that is not
# below (say sim including hernav/rl/agent.hpp) fails to compile with "No such file or directory"
# (docs/architecture.md; the test architecture.* checks it).
#
#   hernav_module(sim DEPS core)
#   hernav_module(cli DEPS pipeline exp PCH <CLI/CLI.hpp>)   # a precompiled header of its own
#
# Modules must be declared bottom-up: a module's view is its own folder plus its dependencies' views.
function(hernav_module name)
  cmake_parse_arguments(MODULE "" "" "DEPS;PCH" ${ARGN})
  set(visible ${name})
  foreach(dep IN LISTS MODULE_DEPS)
    if(NOT TARGET hernav_${dep})
      message(FATAL_ERROR "hernav_module(${name}): module '${dep}' must be declared before it")
    endif()
    get_property(dep_visible GLOBAL PROPERTY HERNAV_VISIBLE_${dep})
    list(APPEND visible ${dep_visible})
  endforeach()
  list(REMOVE_DUPLICATES visible)
  set_property(GLOBAL PROPERTY HERNAV_VISIBLE_${name} ${visible})

  set(view "${CMAKE_BINARY_DIR}/include-views/${name}")
  file(REMOVE_RECURSE "${view}")
  file(MAKE_DIRECTORY "${view}/hernav")
  foreach(module IN LISTS visible)
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/include/hernav/${module}" "${view}/hernav/${module}" SYMBOLIC)
  endforeach()

  file(GLOB sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/${name}/*.cpp")
  add_library(hernav_${name} STATIC ${sources})
  # Private headers of a module (scenegen's parts) sit beside its sources.
  target_include_directories(hernav_${name} PUBLIC "${view}" PRIVATE "${PROJECT_SOURCE_DIR}/src/${name}")
  hernav_enable_warnings(hernav_${name})
  # Unity batches, as the test programs have: the headers' inline code and the Eigen products
  # they share are compiled once per batch of eight sources, not per source (a clean build of the
  # binary on two Zen 1 cores: 208 s against 271; docs/architecture.md). A helper in a source's
  # anonymous namespace needs a name unique within its module.
  set_target_properties(hernav_${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  # core precompiles the common headers and the other modules reuse them, unless a module names
  # headers of its own (cmake/HernavPch.cmake).
  if(name STREQUAL "core" OR MODULE_PCH)
    hernav_precompile(hernav_${name} HEADERS ${MODULE_PCH})
  else()
    hernav_precompile(hernav_${name} REUSE_FROM hernav_core)
  endif()
  foreach(dep IN LISTS MODULE_DEPS)
    target_link_libraries(hernav_${name} PUBLIC hernav_${dep})
  endforeach()
endfunction()
