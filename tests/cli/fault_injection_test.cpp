// Fault injection: each long command of the pipeline is killed with SIGKILL at random moments
// and run again until it finishes by itself; the run folder must end as an uninterrupted run's
// does, file for file and byte for byte, but for what names each run (docs/reliability.md). The
// seed is printed; HERNAV_FAULT_SEED=S repeats a failure.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hernav/nn/checkpoint.hpp"
#include "../support/file_text.hpp"

extern char** environ;

namespace hernav {
namespace {

namespace fs = std::filesystem;

// `hernav ARGS` with its output in `log`; SIGKILLed after `kill_after_ms` unless it ended first.
// Returns its exit code, -SIGKILL when it was killed.
int run(const std::string& args, const fs::path& log, int kill_after_ms) {
  const std::string line = "exec " + std::string(HERNAV_BINARY) + " " + args + " >> '" + log.string() + "' 2>&1";
  const char* argv[] = {"/bin/sh", "-c", line.c_str(), nullptr};
  pid_t pid = -1;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kill_after_ms);
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() >= deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// `text` with the second run's folder written as the first's (both names have one length, so
// binary files keep their layout): the dataset and the resolved config name their folder.
std::string as_first(std::string text, const fs::path& first, const fs::path& second) {
  const std::string from = second.string(), to = first.string();
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// Whether a run-folder path is left out of the comparison: the lock (it names a process) and
// the set-asides of killed fresh starts.
bool left_out(const fs::path& relative) {
  return relative.filename() == ".hernav.lock" || relative.string().starts_with("previous-");
}

// What must match between two runs of one config: the same files (no file in one only), every
// one byte for byte, checkpoints entry by entry less their run ids, the autoencoder summary less
// its run id.
void expect_same_folders(const fs::path& want, const fs::path& got) {
  for (const auto& entry : fs::recursive_directory_iterator(got)) {
    const fs::path relative = fs::relative(entry.path(), got);
    if (entry.is_regular_file() && !left_out(relative) && !fs::exists(want / relative))
      ADD_FAILURE() << relative << " is left behind by the faults (an uninterrupted run has no such file)";
  }
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(want)) {
    const fs::path relative = fs::relative(entry.path(), want);
    const std::string name = relative.filename().string();
    if (!entry.is_regular_file() || left_out(relative)) continue;
    const fs::path other = got / relative;
    if (!fs::exists(other)) {
      ADD_FAILURE() << relative << " is missing after the faults";
      continue;
    }
    ++compared;
    if (test::file_text(entry.path()).starts_with("HERNAVCK")) {  // checkpoints and frame datasets
      const nn::Checkpoint a = nn::Checkpoint::load(entry.path()), b = nn::Checkpoint::load(other);
      for (const auto& e : a.entries()) {
        if (e.name.starts_with("lineage.")) continue;  // which run made it, and from which encoder
        EXPECT_TRUE(b.has(e.name) && as_first(b.get(e.name).bytes, want, got) == e.bytes)
            << relative << ": entry " << e.name << " differs";
      }
      EXPECT_EQ(a.entries().size(), b.entries().size()) << relative;
    } else if (name == "ae_summary.json") {
      const auto without_id = [](std::string text) { return text.erase(0, text.find(", \"iteration\"")); };
      EXPECT_EQ(without_id(test::file_text(entry.path())), without_id(test::file_text(other))) << relative;
    } else {
      EXPECT_TRUE(test::file_text(entry.path()) == as_first(test::file_text(other), want, got)) << relative << " differs";
    }
  }
  EXPECT_GT(compared, 12) << "too few files to mean anything";
}

TEST(FaultInjection, KilledAtRandomAndRerunEachStageEndsAsAnUninterruptedRun) {
  const char* given = std::getenv("HERNAV_FAULT_SEED");
  const unsigned seed = given ? static_cast<unsigned>(std::strtoul(given, nullptr, 10)) : std::random_device{}();
  std::printf("fault-injection seed %u (HERNAV_FAULT_SEED=%u repeats it)\n", seed, seed);
  SCOPED_TRACE("HERNAV_FAULT_SEED=" + std::to_string(seed));
  std::mt19937 random(seed);

  const fs::path dir = fs::temp_directory_path() / ("hernav_faults_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Deterministic on every CPU: fp32 on one thread; checkpoints often, so kills land between them.
  const std::string config = std::string(HERNAV_TEST_DATA) +
                             "/tiny.yaml --set precision=fp32 --set ae.train.iterations=60"
                             " --set ae.train.checkpoint_every=7 --set rl.train.episodes=24 --set rl.train.checkpoint_every=5";
  const char* stages[] = {"collect", "train-ae", "train"};
  std::vector<int> straight_ms;  // each stage's time, so the kills land inside it on any machine
  for (const char* stage : stages) {
    const auto began = std::chrono::steady_clock::now();
    ASSERT_EQ(run(std::string(stage) + " " + config + " --run-dir " + (dir / "run-a").string(), dir / "straight.log",
                  600000),
              0)
        << test::file_text(dir / "straight.log");
    straight_ms.push_back(static_cast<int>(
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - began).count()));
  }

  int kills = 0;
  for (std::size_t s = 0; s < std::size(stages); ++s) {
    const std::string stage = stages[s];
    const std::string command = stage + " " + config + " --run-dir " + (dir / "run-b").string();
    // From start-up to the end of the stage's work.
    std::uniform_int_distribution<int> delay(10, std::max(20, straight_ms[s] * 9 / 10));
    int code = -SIGKILL;
    for (int attempt = 0; attempt < 6 && code == -SIGKILL; ++attempt) {
      // A collect killed after its dataset was in place (the rename is its last step) is done.
      if (stage == "collect" && attempt > 0 && fs::exists(dir / "run-b" / "dataset" / "train.frames")) {
        code = 0;
        break;
      }
      code = run(command, dir / "faulty.log", delay(random));
      kills += code == -SIGKILL;
    }
    if (code == -SIGKILL && stage == "collect" && fs::exists(dir / "run-b" / "dataset" / "train.frames")) code = 0;
    if (code == -SIGKILL) code = run(command, dir / "faulty.log", 600000);  // then let it finish
    ASSERT_EQ(code, 0) << stage << ": " << test::file_text(dir / "faulty.log");
  }
  int resumes = 0;
  const std::string said = test::file_text(dir / "faulty.log");
  for (std::size_t at = said.find("resuming from"); at != std::string::npos; at = said.find("resuming from", at + 1))
    ++resumes;
  std::printf("%d kills, %d resumes from a checkpoint\n", kills, resumes);
  EXPECT_GT(kills, 0) << "no kill landed: the delays are too long for this machine";
  expect_same_folders(dir / "run-a", dir / "run-b");
  // The lineage that was left out above holds in the faulty folder: its agent names its encoder.
  const nn::Checkpoint agent = nn::Checkpoint::load(dir / "run-b" / "agent_latest.ckpt");
  EXPECT_EQ(agent.get_text("lineage.encoder_run"),
            nn::Checkpoint::load(dir / "run-b" / "ae_best.ckpt").get_text("lineage.run"));
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace hernav
