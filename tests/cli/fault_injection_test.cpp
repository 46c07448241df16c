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

#include "hernav/nn/checkpoint.hpp"

extern char** environ;

namespace hernav {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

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

// What must match between two runs of one config: every file under `want` but the lock (it
// names a process) and set-aside folders, checkpoints entry by entry less their run ids, the
// autoencoder summary less its run id.
void expect_same_folders(const fs::path& want, const fs::path& got) {
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(want)) {
    const fs::path relative = fs::relative(entry.path(), want);
    const std::string name = relative.filename().string();
    if (!entry.is_regular_file() || name == ".hernav.lock" || relative.string().starts_with("previous-")) continue;
    const fs::path other = got / relative;
    if (!fs::exists(other)) {
      ADD_FAILURE() << relative << " is missing after the faults";
      continue;
    }
    ++compared;
    if (slurp(entry.path()).starts_with("HERNAVCK")) {  // checkpoints and frame datasets
      const nn::Checkpoint a = nn::Checkpoint::load(entry.path()), b = nn::Checkpoint::load(other);
      for (const auto& e : a.entries()) {
        if (e.name.starts_with("lineage.")) continue;  // which run made it, and from which encoder
        EXPECT_TRUE(b.has(e.name) && as_first(b.get(e.name).bytes, want, got) == e.bytes)
            << relative << ": entry " << e.name << " differs";
      }
      EXPECT_EQ(a.entries().size(), b.entries().size()) << relative;
    } else if (name == "ae_summary.json") {
      const auto without_id = [](std::string text) { return text.erase(0, text.find(", \"iteration\"")); };
      EXPECT_EQ(without_id(slurp(entry.path())), without_id(slurp(other))) << relative;
    } else {
      EXPECT_TRUE(slurp(entry.path()) == as_first(slurp(other), want, got)) << relative << " differs";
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
  for (const char* stage : stages)
    ASSERT_EQ(run(std::string(stage) + " " + config + " --run-dir " + (dir / "run-a").string(), dir / "straight.log",
                  600000),
              0)
        << slurp(dir / "straight.log");

  int kills = 0;
  for (const char* stage : stages) {
    const std::string command = std::string(stage) + " " + config + " --run-dir " + (dir / "run-b").string();
    std::uniform_int_distribution<int> delay(20, 900);  // ms: from start-up into the stage's work
    int code = -SIGKILL;
    for (int attempt = 0; attempt < 6 && code == -SIGKILL; ++attempt) {
      code = run(command, dir / "faulty.log", delay(random));
      kills += code == -SIGKILL;
    }
    if (code == -SIGKILL) code = run(command, dir / "faulty.log", 600000);  // then let it finish
    ASSERT_EQ(code, 0) << stage << ": " << slurp(dir / "faulty.log");
  }
  int resumes = 0;
  const std::string said = slurp(dir / "faulty.log");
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
