// A run folder has one writer, and a long command stopped by a signal saves, says how to resume,
// and resumes: tried as a user would, with the binary in the background and real signals.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include <yaml-cpp/yaml.h>

#include "../support/hernav_command.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "../support/file_text.hpp"

extern char** environ;

namespace hernav {
namespace {

namespace fs = std::filesystem;
using test::CommandRun;
using test::hernav;
using test::run_command;

// `hernav ARGS`, started in the background with its output in `log`; returns its process id.
pid_t start(const std::string& args, const fs::path& log) {
  const std::string line = "exec " + std::string(HERNAV_BINARY) + " " + args + " > '" + log.string() + "' 2>&1";
  const char* argv[] = {"/bin/sh", "-c", line.c_str(), nullptr};
  pid_t pid = -1;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return -1;
  return pid;
}

// Waits until `log` holds `text` (true) or 60 s have passed (false).
bool wait_for(const fs::path& log, const std::string& text) {
  for (int i = 0; i < 1200; ++i) {
    if (test::file_text(log).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

// Waits for the process to end (SIGKILL after 60 s); returns its exit code, -signal if a signal ended it.
int finish(pid_t pid) {
  int status = 0;
  for (int i = 0; i < 1200 && ::waitpid(pid, &status, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (::waitpid(pid, &status, WNOHANG) == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    return -SIGKILL;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

class RunFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hernav_folder_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    args_ = std::string(HERNAV_TEST_DATA) + "/tiny.yaml --run-dir " + (dir_ / "run").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string args_;  // the tiny config and the run folder
};

TEST_F(RunFolderTest, OneWriterAtATimeAndASignalSavesAndSaysHowToResume) {
  const CommandRun collect = hernav("collect " + args_);
  ASSERT_EQ(collect.exit_code, 0) << collect.out;

  // train-ae, long, in the background; no periodic checkpoint, so any is the stop's own.
  const fs::path log = dir_ / "train-ae.log";
  const std::string long_ae = " --set ae.train.iterations=1000000 --set ae.train.checkpoint_every=1000000"
                              " --set ae.train.eval_every=1000000";
  const pid_t ae = start("train-ae " + args_ + long_ae, log);
  ASSERT_GT(ae, 0);
  ASSERT_TRUE(wait_for(log, "train-ae: 1000000 iterations")) << test::file_text(log);

  // Every other writer of the folder stops at once, naming the holder; the dataset is untouched.
  const std::string holder = "in use by hernav train-ae (process " + std::to_string(ae) + ")";
  for (const std::string& command : {"train-ae " + args_, "collect " + args_ + " --force", "train " + args_}) {
    const CommandRun second = hernav(command);
    EXPECT_EQ(second.exit_code, 1) << command << ": " << second.out;
    EXPECT_NE(second.out.find(holder), std::string::npos) << command << ": " << second.out;
  }
  EXPECT_TRUE(fs::exists(dir_ / "run" / "dataset" / "train.frames"));

  ::kill(ae, SIGINT);
  EXPECT_EQ(finish(ae), 128 + SIGINT) << test::file_text(log);
  const std::string stopped = test::file_text(log);
  std::smatch at;
  ASSERT_TRUE(std::regex_search(stopped, at, std::regex("stopped at iteration ([0-9]+) of 1000000"))) << stopped;
  EXPECT_NE(stopped.find("resume with: " + std::string(HERNAV_BINARY) + " train-ae"), std::string::npos) << stopped;
  ASSERT_TRUE(fs::exists(dir_ / "run" / "ae_latest.ckpt"));

  // The folder is free again, and the saved iteration is where training goes on.
  const long iteration = std::stol(at[1]);
  const CommandRun resumed = hernav("train-ae " + args_ + " --set ae.train.iterations=" + std::to_string(iteration + 2));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out;
  EXPECT_NE(resumed.out.find("at iteration " + std::to_string(iteration)), std::string::npos) << resumed.out;

  // train, stopped by SIGTERM: its checkpoint, and a resume command without --restart.
  const fs::path train_log = dir_ / "train.log";
  const pid_t train = start("train " + args_ + " --restart --set rl.train.episodes=1000000"
                            " --set rl.train.checkpoint_every=1000000 --set rl.train.eval_every=1000000",
                            train_log);
  ASSERT_GT(train, 0);
  ASSERT_TRUE(wait_for(train_log, "train: 1000000 episodes")) << test::file_text(train_log);
  ::kill(train, SIGTERM);
  EXPECT_EQ(finish(train), 128 + SIGTERM) << test::file_text(train_log);
  const std::string train_out = test::file_text(train_log);
  EXPECT_NE(train_out.find("stopped at episode "), std::string::npos) << train_out;
  const std::size_t resume = train_out.find("resume with: ");
  ASSERT_NE(resume, std::string::npos) << train_out;
  EXPECT_EQ(train_out.find("--restart", resume), std::string::npos) << train_out;
  // --restart turned resuming off for that call; the command that goes on turns it back on.
  EXPECT_NE(train_out.find("--set rl.train.resume=true", resume), std::string::npos) << train_out;
  EXPECT_TRUE(fs::exists(dir_ / "run" / "agent_latest.ckpt"));
}

// The issue's case: `train-ae --restart` killed before its first checkpoint, then `train-ae`. The
// second call must start over, not resume (or call finished) the run the restart replaced.
TEST_F(RunFolderTest, ARestartKilledBeforeItsFirstCheckpointLeavesNoMixedFolder) {
  const CommandRun collect = hernav("collect " + args_);
  ASSERT_EQ(collect.exit_code, 0) << collect.out;
  const CommandRun first = hernav("train-ae " + args_);
  ASSERT_EQ(first.exit_code, 0) << first.out;

  const fs::path log = dir_ / "restart.log";
  const pid_t restart = start("train-ae " + args_ + " --restart --set ae.train.iterations=1000000"
                              " --set ae.train.checkpoint_every=1000000 --set ae.train.eval_every=1000000", log);
  ASSERT_GT(restart, 0);
  ASSERT_TRUE(wait_for(log, "train-ae: 1000000 iterations")) << test::file_text(log);
  ::kill(restart, SIGKILL);
  EXPECT_EQ(finish(restart), -SIGKILL);
  const std::string said = test::file_text(log);
  EXPECT_NE(said.find("the previous run's files"), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(dir_ / "run" / "ae_latest.ckpt")) << "the replaced run's checkpoint is still in place";

  const CommandRun after = hernav("train-ae " + args_);
  ASSERT_EQ(after.exit_code, 0) << after.out;
  EXPECT_EQ(after.out.find("resuming"), std::string::npos) << after.out;
  EXPECT_EQ(after.out.find("already trained"), std::string::npos) << after.out;
  int previous = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "run"))
    if (entry.path().filename().string().starts_with("previous-")) {
      ++previous;
      EXPECT_TRUE(fs::exists(entry.path() / "ae_latest.ckpt")) << entry.path();
    }
  EXPECT_EQ(previous, 1) << "the first run's files, set aside once";
}

// A write that fails (here past a file-size limit, as a full disk would) is one line naming the
// file and the reason, and the checkpoint from before stays whole and loadable.
TEST_F(RunFolderTest, AFailedWriteIsOneLineNamingTheFileAndKeepsThePreviousCheckpoint) {
  const CommandRun collect = hernav("collect " + args_);
  ASSERT_EQ(collect.exit_code, 0) << collect.out;
  const CommandRun first = hernav("train-ae " + args_);  // 20 iterations, a checkpoint every 10
  ASSERT_EQ(first.exit_code, 0) << first.out;
  const fs::path latest = dir_ / "run" / "ae_latest.ckpt";
  const std::string before = test::file_text(latest);
  ASSERT_GT(before.size(), 150000u) << "the limit below must fall between the small files and this checkpoint";

  const fs::path log = dir_ / "limited.log";
  const std::string line = "exec " + std::string(HERNAV_BINARY) + " train-ae " + args_ + " --set ae.train.iterations=40";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlimit limit{150000, 150000};
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || ::setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(99);
    ::dup2(out, 1);
    ::dup2(out, 2);
    ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
    _exit(98);
  }
  EXPECT_EQ(finish(child), 1) << test::file_text(log);
  const std::string said = test::file_text(log);
  EXPECT_NE(said.find("hernav: error: " + latest.string() + ": cannot write: File too large"), std::string::npos) << said;
  EXPECT_EQ(said.find("hernav: error"), said.rfind("hernav: error")) << "more than one error line: " << said;
  EXPECT_EQ(test::file_text(latest), before) << "the previous checkpoint changed";
  for (const auto& entry : fs::directory_iterator(dir_ / "run"))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << entry.path();
  const CommandRun loads = hernav("train-ae " + args_);
  EXPECT_EQ(loads.exit_code, 0) << loads.out;
  EXPECT_NE(loads.out.find("already trained for 20 iterations"), std::string::npos) << loads.out;
}

// Every file names the run that made it; train refuses an encoder of another autoencoder run
// than the folder's, and an agent resumed on another encoder than it was trained on; eval says
// what it evaluated.
TEST_F(RunFolderTest, RunIdsTieEachFileToItsRunAndTrainRefusesAForeignEncoder) {
  const std::string other = std::string(HERNAV_TEST_DATA) + "/tiny.yaml --run-dir " + (dir_ / "other").string();
  for (const std::string& args : {args_, other}) {
    for (const char* command : {"collect ", "train-ae "}) {
      const CommandRun run = hernav(command + args);
      ASSERT_EQ(run.exit_code, 0) << command << args << ": " << run.out;
    }
  }
  const fs::path run = dir_ / "run";
  const YAML::Node summary = YAML::LoadFile((run / "ae_summary.json").string());
  const std::string ae_run = summary["run_id"].as<std::string>();
  EXPECT_EQ(ae_run.size(), 16u) << ae_run;
  EXPECT_EQ(nn::Checkpoint::load(run / "ae_best.ckpt").get_text("lineage.run"), ae_run);
  EXPECT_EQ(nn::Checkpoint::load(run / "ae_latest.ckpt").get_text("lineage.run"), ae_run);
  const std::string other_run = YAML::LoadFile((dir_ / "other" / "ae_summary.json").string())["run_id"].as<std::string>();
  EXPECT_NE(other_run, ae_run);

  const CommandRun train = hernav("train " + args_);
  ASSERT_EQ(train.exit_code, 0) << train.out;
  // The evaluation line gives the training seconds, evaluations left out (experiments/sb3-comparison/
  // compare_sb3.py and tune_hernav.py time hernav by them, through tune_hernav.EVALUATION_LINE).
  std::smatch seconds;
  ASSERT_TRUE(std::regex_search(
      train.out, seconds,
      std::regex(R"(train: episode \d+: greedy success [0-9.]+, .*, after ([0-9.e+-]+) s of training \(evaluations left out\))")))
      << train.out;
  EXPECT_GT(std::stod(seconds[1].str()), 0.0);
  const nn::Checkpoint agent = nn::Checkpoint::load(run / "agent_latest.ckpt");
  EXPECT_EQ(agent.get_text("lineage.encoder_run"), ae_run);
  const CommandRun eval = hernav("eval " + args_ + " --episodes 3");
  ASSERT_EQ(eval.exit_code, 0) << eval.out;
  const YAML::Node used = YAML::LoadFile((run / "eval" / "eval.json").string())["used"];
  EXPECT_EQ(used["agent"].as<std::string>(), (run / "agent_latest.ckpt").string());
  EXPECT_EQ(used["agent_run"].as<std::string>(), agent.get_text("lineage.run"));
  EXPECT_EQ(used["encoder"].as<std::string>(), (run / "ae_best.ckpt").string());
  EXPECT_EQ(used["encoder_run"].as<std::string>(), ae_run);
  EXPECT_EQ(YAML::LoadFile((run / "eval" / "eval.json").string())["goals"].as<std::string>(), "train");
  // Several goal sets: each into its own folder, one JSON object keyed by set.
  const CommandRun sets = hernav("eval " + args_ + " --episodes 3 --goals validation --goals train --json");
  ASSERT_EQ(sets.exit_code, 0) << sets.out;
  EXPECT_EQ(YAML::LoadFile((run / "eval-validation" / "eval.json").string())["goals"].as<std::string>(), "validation");
  EXPECT_EQ(YAML::LoadFile((run / "eval-train" / "eval.json").string())["goals"].as<std::string>(), "train");
  EXPECT_NE(sets.out.find("{\"validation\":"), std::string::npos) << sets.out;
  // A finished run evaluated with its folder alone: its own config (the bundled default would
  // describe another network and fail), then a shipped copy of it: the report goes elsewhere,
  // and the shipped folder is left as it was.
  const CommandRun own = hernav("eval --run-dir " + run.string() + " --episodes 3");
  ASSERT_EQ(own.exit_code, 0) << own.out;
  EXPECT_NE(own.out.find("the run folder's own config"), std::string::npos) << own.out;
  const fs::path shipped = dir_ / "shipped";
  fs::create_directories(shipped);
  for (const char* f : {"agent_latest.ckpt", "ae_best.ckpt", "config.resolved.yaml"}) fs::copy_file(run / f, shipped / f);
  std::ofstream(shipped / "shipped.json") << "{}\n";
  const CommandRun from_shipped = run_command("cd '" + dir_.string() + "' && " + std::string(HERNAV_BINARY) +
                                              " eval --run-dir shipped --episodes 3");
  ASSERT_EQ(from_shipped.exit_code, 0) << from_shipped.out;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "runs" / "eval-shipped" / "eval.json")) << from_shipped.out;
  EXPECT_FALSE(fs::exists(shipped / "eval")) << "the shipped folder stays as committed";
  const CommandRun elsewhere = hernav("eval --run-dir " + shipped.string() + " --episodes 3 --output " + (dir_ / "mine").string());
  ASSERT_EQ(elsewhere.exit_code, 0) << elsewhere.out;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "mine" / "eval.json")) << elsewhere.out;

  const CommandRun unknown = hernav("eval " + args_ + " --goals held-out");
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.out.find("--goals"), std::string::npos) << unknown.out;

  // The agent, resumed on another run's encoder: refused, one line, with what to do.
  const CommandRun swapped = hernav("train " + args_ + " --set rl.train.episodes=24 --set rl.train.encoder=" +
                                    (dir_ / "other" / "ae_best.ckpt").string());
  EXPECT_EQ(swapped.exit_code, 1) << swapped.out;
  EXPECT_NE(swapped.out.find("trained on the encoder of autoencoder run " + ae_run), std::string::npos) << swapped.out;
  EXPECT_NE(swapped.out.find("hernav train --restart"), std::string::npos) << swapped.out;

  // The folder's ae_best.ckpt replaced by another run's: the folder mixes two runs, and train says so.
  fs::copy_file(dir_ / "other" / "ae_best.ckpt", run / "ae_best.ckpt", fs::copy_options::overwrite_existing);
  const CommandRun mixed = hernav("train " + args_ + " --restart");
  EXPECT_EQ(mixed.exit_code, 1) << mixed.out;
  EXPECT_NE(mixed.out.find("is from autoencoder run " + other_run + " but " + (run / "ae_latest.ckpt").string() +
                           " from run " + ae_run),
            std::string::npos)
      << mixed.out;
}

}  // namespace
}  // namespace hernav
