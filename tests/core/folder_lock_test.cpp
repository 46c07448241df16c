// One writer per run folder: a second lock fails at once naming the holder; the lock goes with
// its holder, however the holder ends; a wait for it ends on the first Ctrl-C.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include "hernav/core/error.hpp"
#include "hernav/core/folder_lock.hpp"
#include "hernav/core/stop_request.hpp"

namespace hernav {
namespace {

namespace fs = std::filesystem;

class FolderLockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hernav_lock_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(FolderLockTest, SecondWriterFailsNamingTheHolderUntilTheFirstIsDone) {
  {
    const FolderLock first(dir_, "train");
    try {
      const FolderLock second(dir_, "train-ae");
      FAIL() << "a second lock on a held folder succeeded";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(dir_.string()), std::string::npos) << message;
      EXPECT_NE(message.find("in use by hernav train (process " + std::to_string(::getpid()) + ")"), std::string::npos)
          << message;
    }
  }
  EXPECT_NO_THROW(FolderLock(dir_, "train-ae")) << "the lock outlived its holder";
}

TEST_F(FolderLockTest, AKilledHolderLeavesNoStaleLock) {
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const FolderLock held(dir_, "collect");
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) _exit(2);
    ::pause();  // until the parent kills it
    _exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  try {
    const FolderLock blocked(dir_, "train");
    ADD_FAILURE() << "the child's lock did not hold";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hernav collect (process " + std::to_string(child) + ")"), std::string::npos)
        << e.what();
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_NO_THROW(FolderLock(dir_, "train")) << "a SIGKILLed holder's lock stayed";
  ::close(ready[0]);
  ::close(ready[1]);
}

// A shard waiting for another's shared stage must stop on the first Ctrl-C, not when the holder
// finishes.
TEST_F(FolderLockTest, AFirstSignalEndsAWaitForTheLock) {
  const FolderLock held(dir_, "experiment");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const StopOnSignal stop;
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) _exit(2);
    try {
      const FolderLock waiting(dir_, "experiment", LockMode::wait);
      _exit(3);  // got the lock its parent holds
    } catch (const Stopped& s) {
      _exit(s.signal() == SIGINT ? 0 : 4);
    } catch (...) {
      _exit(5);
    }
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ::kill(child, SIGINT);
  int status = 0;
  for (int i = 0; i < 200 && ::waitpid(child, &status, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (::waitpid(child, &status, WNOHANG) == 0) {
    ::kill(child, SIGKILL);
    ::waitpid(child, &status, 0);
    FAIL() << "the first SIGINT did not end the wait";
  }
  ASSERT_TRUE(WIFEXITED(status)) << "the SIGINT ended the waiting process instead of stopping it";
  EXPECT_EQ(WEXITSTATUS(status), 0);
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST_F(FolderLockTest, AFolderThatCannotHoldTheLockFileIsOneError) {
  EXPECT_THROW(FolderLock(dir_ / "missing", "train"), Error);
}

}  // namespace
}  // namespace hernav
