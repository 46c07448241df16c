#include "hernav/core/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <utility>

#include "hernav/core/error.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/stop_request.hpp"

namespace hernav {

namespace {

// What the holder wrote into the lock file: "<pid> <command>", or empty while it is writing.
std::string holder_of(int fd) {
  std::string text(256, '\0');
  const ssize_t n = ::pread(fd, text.data(), text.size(), 0);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

// "hernav train (process 12)" from the lock file's note.
std::string describe(const std::string& holder) {
  const std::size_t space = holder.find(' ');
  if (holder.empty()) return "another hernav process";
  if (space == std::string::npos) return "hernav (process " + holder + ")";
  return "hernav " + holder.substr(space + 1) + " (process " + holder.substr(0, space) + ")";
}

}  // namespace

std::filesystem::path FolderLock::file_in(const std::filesystem::path& folder, std::string_view name) {
  return folder / name;
}

FolderLock::FolderLock(const std::filesystem::path& folder, std::string_view command, LockMode mode,
                       std::string_view name) {
  const std::filesystem::path file = file_in(folder, name);
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(file.string(), ": cannot open the run folder's lock file: ", std::strerror(errno));
  const int kind = mode == LockMode::shared ? LOCK_SH : LOCK_EX;
  if (::flock(fd_, kind | LOCK_NB) != 0) {
    int error = errno;
    const std::string holder = holder_of(fd_);
    if (error == EWOULDBLOCK && mode == LockMode::wait) {
      log::info(folder.string(), ": waiting for ", describe(holder), " to finish there");
      // Polled, not a blocking flock: that one restarts after the stop handler (SA_RESTART), so a
      // Ctrl-C would only be seen once the holder finished.
      while ((error = ::flock(fd_, LOCK_EX | LOCK_NB) == 0 ? 0 : errno) == EWOULDBLOCK || error == EINTR) {
        if (stop_requested()) {
          ::close(fd_);
          fd_ = -1;
          throw_stopped(folder.string() + ": stopped while waiting for " + describe(holder) + " to finish there");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    if (error != 0) {
      ::close(fd_);
      fd_ = -1;
      if (error != EWOULDBLOCK) fail(file.string(), ": cannot lock the run folder: ", std::strerror(error));
      fail(folder.string(), ": in use by ", describe(holder), "; wait for it to finish, stop it, or use another --run-dir");
    }
  }
  const std::string holder = std::to_string(::getpid()) + " " + std::string(command) + "\n";
  // Only a note for the next writer's error: the lock holds whether or not it could be written.
  [[maybe_unused]] const bool noted =
      ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, holder.data(), holder.size(), 0) == static_cast<ssize_t>(holder.size());
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the only descriptor releases the flock
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

}  // namespace hernav
