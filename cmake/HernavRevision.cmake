# Run at every build (the hernav_revision target): writes `git describe --always --dirty` of
# SOURCE_DIR into OUT as a C string literal, and touches OUT only when the revision changed, so an
# unchanged revision rebuilds nothing. Outside a checkout the revision is "unknown".
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR revision STREQUAL "")
  set(revision "unknown")
endif()
set(text "\"${revision}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
