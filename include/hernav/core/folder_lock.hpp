// One writer per run folder (docs/reliability.md): an exclusive flock(2) on FOLDER/.hernav.lock,
// held while a command writes there. The kernel drops it when the process ends, however it ends,
// so a kill -9 leaves no stale lock behind. The file names the holder (process id and command),
// for the error the next writer sees.
#pragma once
#include <filesystem>
#include <string_view>

namespace hernav {

class FolderLock {
 public:
  // Locks `folder` (which must exist) for `command`; an Error naming the holder, at once, when
  // another process (or another FolderLock of this one) holds it.
  FolderLock(const std::filesystem::path& folder, std::string_view command);
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  static std::filesystem::path file_in(const std::filesystem::path& folder);

 private:
  int fd_ = -1;
};

}  // namespace hernav
