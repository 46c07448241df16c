// File writes that never leave a half-written file behind, and checksums to detect damage.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace hernav {

// Writes `bytes` to a temporary file beside `path`, flushes it to disk and renames it over
// `path`, so readers see either the old file or the whole new one.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// Reads a whole file; a missing or unreadable file is an Error naming it.
std::string read_file(const std::filesystem::path& path);

// CRC-32 (zlib) of a byte range.
std::uint32_t crc32_of(const void* data, std::size_t size, std::uint32_t seed = 0);

// Whether `path` is a regular file, never throwing: a path the system rejects (a name too long,
// a loop of links) is no file. `why`, when given, gets the system's reason, or is left empty.
bool is_file(const std::filesystem::path& path, std::string* why = nullptr);

// Creates the folder (and its parents); an Error if it cannot.
void make_directories(const std::filesystem::path& path);

}  // namespace hernav
