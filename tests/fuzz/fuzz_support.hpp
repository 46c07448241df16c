// What every fuzz target shares: the input as a file (the readers take paths, as users give
// them) and the rule of the project for bad input, checked on every input: a reader fails only
// with hernav::Error, the one clear line the command line prints. Any other exception, a crash,
// a hang or a sanitizer report is a finding.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"

namespace hernav::fuzz {

// A folder of this process's own for the inputs written as files.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const char* shm = "/dev/shm";
    const auto base = std::filesystem::is_directory(shm) ? std::filesystem::path(shm) : std::filesystem::temp_directory_path();
    auto d = base / ("hernav_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path write_input(const std::string& name, std::string_view bytes) {
  const auto file = scratch() / name;
  std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

// A checkpoint file's bytes with the header's payload size and CRC-32 made those of the bytes
// after the header (nn/checkpoint.hpp: the u64 at offset 16 and the u32 at 24; the payload
// starts at 32). Without it nearly every mutation stops at those checks and the entry parser
// behind them is never reached (the checks themselves have unit tests).
inline std::string with_valid_header(std::string_view bytes) {
  std::string fixed(bytes);
  if (fixed.size() < 32) return fixed;
  const auto put = [&](std::size_t at, std::uint64_t value, int size) {
    for (int k = 0; k < size; ++k) fixed[at + static_cast<std::size_t>(k)] = static_cast<char>((value >> (8 * k)) & 0xff);
  };
  put(16, fixed.size() - 32, 8);
  put(24, crc32_of(fixed.data() + 32, fixed.size() - 32), 4);
  return fixed;
}

// Runs `read`; an Error is the expected answer to bad input, anything else aborts (a finding).
template <class F>
void expect_clean(F&& read) {
  try {
    read();
  } catch (const Error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: an exception that is not a hernav::Error: %s\n", e.what());
    std::abort();
  }
}

}  // namespace hernav::fuzz
