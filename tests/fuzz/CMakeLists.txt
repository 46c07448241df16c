# libFuzzer targets for the readers of user input (docs/reliability.md): -DHERNAV_FUZZ=ON with
# clang builds everything with -fsanitize=fuzzer-no-link,address,undefined and these four with
# libFuzzer's main. Seed corpora are in tests/fuzz/corpus/<target>/.
set(fuzz_targets config=pipeline scene=sim checkpoint=nn frames=ae)
foreach(entry IN LISTS fuzz_targets)
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 name)
  list(GET pair 1 library)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE hernav_${library})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE HERNAV_FUZZ_ROOM="${PROJECT_SOURCE_DIR}/tests/data/small_room")
  hernav_enable_warnings(fuzz_${name})
endforeach()
