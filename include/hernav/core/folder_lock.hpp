// One writer per run folder (docs/reliability.md): an exclusive flock(2) on FOLDER/.hernav.lock,
// held while a command writes there. The kernel drops it when the process ends, however it ends,
// so a kill -9 leaves no stale lock behind. The file names the holder (process id and command),
// for the error the next writer sees.
#pragma once
#include <filesystem>
#include <string_view>

namespace hernav {

// exclusive: the only holder, or an Error at once. shared: one of several holders that exclude an
// exclusive one (the shards of an experiment against a whole call), or an Error at once. wait:
// exclusive, waiting (and saying so) while another process holds it; a stop request (Ctrl-C under
// a StopOnSignal) ends the wait with Stopped.
enum class LockMode { exclusive, shared, wait };

class FolderLock {
 public:
  // Locks `folder` (which must exist) for `command` through its lock file `name`; an Error naming
  // the holder, at once, when another process (or another FolderLock of this one) holds it and
  // the mode does not allow both.
  FolderLock(const std::filesystem::path& folder, std::string_view command, LockMode mode = LockMode::exclusive,
             std::string_view name = kDefaultName);
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  static constexpr std::string_view kDefaultName = ".hernav.lock";
  static std::filesystem::path file_in(const std::filesystem::path& folder, std::string_view name = kDefaultName);

 private:
  int fd_ = -1;
};

}  // namespace hernav
