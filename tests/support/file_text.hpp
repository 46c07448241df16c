// A file's text for tests that wait on a log another process writes: empty while the file is
// not there yet (core's read_file fails instead).
#pragma once
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hernav::test {

inline std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace hernav::test
