#include "hernav/core/files.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "hernav/core/error.hpp"

namespace hernav {

void write_file_atomic(const std::filesystem::path& path, std::string_view bytes) {
  const std::filesystem::path temporary = path.string() + ".tmp" + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) fail(path.string(), ": cannot write: ", std::strerror(errno));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      std::filesystem::remove(temporary);
      fail(path.string(), ": cannot write: ", reason);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    std::filesystem::remove(temporary);
    fail(path.string(), ": cannot flush to disk: ", reason);
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary);
    fail(path.string(), ": cannot replace: ", ec.message());
  }
}

std::string read_file(const std::filesystem::path& path) {
  // A folder opens as a stream of 0 bytes on Linux; say what it is instead of "truncated".
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path.string(), ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path.string(), ": cannot open: ", std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) fail(path.string(), ": read error");
  return buffer.str();
}

std::uint32_t crc32_of(const void* data, std::size_t size, std::uint32_t seed) {
  uLong crc = seed;
  const auto* bytes = static_cast<const Bytef*>(data);
  while (size > 0) {
    const uInt chunk = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = ::crc32(crc, bytes, chunk);
    bytes += chunk;
    size -= chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

bool is_file(const std::filesystem::path& path, std::string* why) {
  std::error_code ec;
  const bool file = std::filesystem::is_regular_file(path, ec);
  if (why) *why = ec && ec != std::errc::no_such_file_or_directory ? ec.message() : "";
  return file;
}

void make_directories(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) fail(path.string(), ": cannot create folder: ", ec.message());
}

}  // namespace hernav
