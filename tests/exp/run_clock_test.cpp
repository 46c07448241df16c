// A run's seconds over every call that worked on it: a call that ends counts to its end, a killed
// one to the newest file it wrote, so a run resumed after a kill -9 states its whole cost.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hernav/exp/run_clock.hpp"

namespace hernav::exp {
namespace {

namespace fs = std::filesystem;

constexpr double kT = 1.8e9;  // a unix time in 2027

class RunClockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hernav_run_clock_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes `name` in the run folder with the modification time `unix`.
  void write_at(const std::string& name, double unix) {
    std::ofstream(dir_ / name) << "episode\n";
    timespec times[2];
    times[0].tv_sec = times[1].tv_sec = static_cast<time_t>(unix);
    times[0].tv_nsec = times[1].tv_nsec = 0;
    ASSERT_EQ(::utimensat(AT_FDCWD, (dir_ / name).c_str(), times, 0), 0);
  }
  fs::path dir_;
};

TEST_F(RunClockTest, ACallThatEndsCountsToItsEnd) {
  begin_run_call(dir_, kT);
  EXPECT_DOUBLE_EQ(end_run_call(dir_, kT + 60.5), 60.5);
}

TEST_F(RunClockTest, AKilledCallCountsToTheNewestFileItWrote) {
  begin_run_call(dir_, kT);
  write_at("train.csv", kT + 40);
  write_at("agent_latest.ckpt", kT + 25);
  // killed here; a later call resumes the run
  begin_run_call(dir_, kT + 1000);
  EXPECT_DOUBLE_EQ(end_run_call(dir_, kT + 1030), 40 + 30);
}

TEST_F(RunClockTest, AKilledCallThatWroteNothingCountsNothing) {
  fs::create_directories(dir_);
  write_at("config.resolved.yaml", kT - 500);  // from a call before it
  begin_run_call(dir_, kT);
  begin_run_call(dir_, kT + 1000);
  EXPECT_DOUBLE_EQ(end_run_call(dir_, kT + 1010), 10);
}

TEST_F(RunClockTest, TwoKillsInARowAreEachClosedOnce) {
  begin_run_call(dir_, kT);
  write_at("train.csv", kT + 100);
  begin_run_call(dir_, kT + 1000);  // closes the first at +100
  write_at("train.csv", kT + 1200);
  begin_run_call(dir_, kT + 2000);  // closes the second at +1200, the first stays at +100
  EXPECT_DOUBLE_EQ(end_run_call(dir_, kT + 2005), 100 + 200 + 5);
}

}  // namespace
}  // namespace hernav::exp
