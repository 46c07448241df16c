// `hernav experiment` end to end on a tiny two-configuration, one-seed file: the runs, the
// resumption (a second call runs nothing), results.json and report.md.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hernav/core/folder_lock.hpp"
#include "hernav/task/episode_file.hpp"

#include "../support/hernav_command.hpp"

namespace {

namespace fs = std::filesystem;

using hernav::test::CommandRun;
using hernav::test::hernav;
using hernav::test::run_command;

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The run folders `--list` prints (the last field of each line).
std::set<std::string> listed_folders(const std::string& out) {
  std::set<std::string> folders;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line))
    if (const auto at = line.rfind("  "); at != std::string::npos) folders.insert(line.substr(at + 2));
  return folders;
}

// Replaces the first `from` in `file` by `to`.
void edit(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = slurp(file);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << file;
  text.replace(at, from.size(), to);
  std::ofstream(file) << text;
}

// The report's way of writing a rate of one seed ("72 %").
std::string percent(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f %%", 100 * v);
  return buffer;
}

// The report's Table A.4 cell of one seed: its rate, then the 95 % Wilson interval eval.json gives
// ("72 % (60.1–81.2)").
std::string table_cell(const YAML::Node& eval) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, " (%.1f–%.1f)", 100 * eval["success_rate_ci95"][0].as<double>(),
                100 * eval["success_rate_ci95"][1].as<double>());
  return percent(eval["success_rate"].as<double>()) + buffer;
}

// The metrics the report aggregates (exp/report.cpp), all present in every eval.json.
const char* const kMetrics[] = {"success_rate", "collision_rate", "timeout_rate", "spl", "f1", "mean_steps_success"};

// `got` says what `want` (a run's eval.json) says: the same number, or null for null.
void expect_same_number(const YAML::Node& got, const YAML::Node& want, const std::string& what) {
  ASSERT_TRUE(got.IsDefined() && want.IsDefined()) << what << " is missing";
  if (want.IsNull()) {
    EXPECT_TRUE(got.IsNull()) << what;
    return;
  }
  ASSERT_TRUE(got.IsScalar()) << what;
  EXPECT_DOUBLE_EQ(got.as<double>(), want.as<double>()) << what;
}

// What an evaluation of `episodes` episodes of at most `max_steps` steps must say of itself:
// rates that are counts of those episodes, one ending each, SPL at most the success rate, and
// the steps in the action counts.
void expect_consistent_eval(const YAML::Node& eval, int episodes, int max_steps, const std::string& what) {
  ASSERT_EQ(eval["episodes"].as<int>(), episodes) << what;
  const double success = eval["success_rate"].as<double>(), collision = eval["collision_rate"].as<double>(),
               timeout = eval["timeout_rate"].as<double>();
  for (const double rate : {success, collision, timeout})
    EXPECT_NEAR(rate * episodes, std::round(rate * episodes), 1e-6) << what << ": " << rate << " is no count of "
                                                                    << episodes << " episodes";
  EXPECT_NEAR(success + collision + timeout, 1.0, 1e-6) << what << ": every episode ends one way";
  EXPECT_LE(eval["spl"].as<double>(), success + 1e-6) << what;
  EXPECT_EQ(eval["mean_steps_success"].IsNull(), success == 0) << what;
  long steps = 0;
  for (const auto& n : eval["action_counts"]) steps += n.as<long>();
  EXPECT_GE(steps, episodes) << what;
  EXPECT_LE(steps, long(episodes) * max_steps) << what;
}

// A tiny preset: the 2.4 m test room at 32x32, a small autoencoder, a few short episodes.
void write_tiny_preset(const fs::path& file, int threads) {
  std::ofstream(file) << "threads: " << threads << "\n"
                                                   "sim:\n"
                                                   "  scenes: [" << HERNAV_TEST_DATA << "/small_room/scene.yaml]\n"
                                                   "  max_steps: 30\n"
                                                   "  camera: {width: 32, height: 32}\n"
                                                   "dataset:\n"
                                                   "  frames_per_scene: 24\n"
                                                   "  generated: {train_per_category: 0, test_per_category: 1, categories: [bathroom], seed: 3}\n"
                                                   "ae:\n"
                                                   "  model: {resolution: 32, latent: 16, bottleneck_channels: 4,\n"
                                                   "          encoder_widths: [4, 8, 8, 8, 8, 8], encoder_strides: [2, 2, 2, 2, 1, 1],\n"
                                                   "          decoder_widths: [8, 8, 8, 8, 4, 3], decoder_strides: [2, 2, 2, 2, 1, 1]}\n"
                                                   "  train: {iterations: 20, eval_every: 10, checkpoint_every: 10, batch_size: 8, eval_batch_size: 8}\n"
                                                   "rl:\n"
                                                   "  network: {lstm_units: 16, fc_units: 16}\n"
                                                   "  replay: {batch_size: 4}\n"
                                                   "  train: {episodes: 12, updates_per_episode: 2, warmup_transitions: 20, eval_every: 6,\n"
                                                   "          eval_episodes: 4, checkpoint_every: 6}\n"
                                                   "  eval: {episodes: 5}\n";
}

class ExperimentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hernav_exp_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write_tiny_preset(dir_ / "tiny.yaml", 2);
    std::ofstream(dir_ / "two.yaml") << "base: tiny.yaml\n"
                                        "run_dir: " << (dir_ / "experiment").string() << "\n"
                                        "seeds: 1\n"
                                        "notes: A tiny run of the test suite.\n"
                                        "rules:\n"
                                        "  thesis: [task.collision_ends_episode=true, rl.her.strategy=thesis]\n"
                                        "  hernav: [task.collision_ends_episode=false, rl.her.strategy=future]\n"
                                        "configs:\n"
                                        "  - {name: shaped, row: '1', set: [task.reward.kind=shaped], thesis_success: 0.72,\n"
                                        "     target: 0.95, evaluate: [validation, train, test]}\n"
                                        "  - {name: sparse, row: '2', rules: [hernav], set: [task.reward.kind=sparse, rl.inputs=images_only]}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ExperimentTest, RunsEveryConfigurationWritesTheReportAndResumes) {
  const CommandRun first = hernav("experiment " + (dir_ / "two.yaml").string());
  ASSERT_EQ(first.exit_code, 0) << first.out;
  const fs::path root = dir_ / "experiment";
  for (const char* run : {"runs/shaped/thesis/seed-1", "runs/shaped/hernav/seed-1", "runs/sparse/hernav/seed-1"}) {
    EXPECT_TRUE(fs::exists(root / run / "result.json")) << run;
    EXPECT_TRUE(fs::exists(root / run / "eval-train" / "eval.json")) << run;
  }
  EXPECT_TRUE(fs::exists(root / "runs/shaped/hernav/seed-1/eval-test/eval.json"));
  EXPECT_TRUE(fs::exists(root / "runs/sparse/hernav/seed-1/eval-validation/eval.json")) << "the default sets";
  EXPECT_FALSE(fs::exists(root / "runs/sparse/hernav/seed-1/eval-test"));
  // Each run followed its rules and configuration.
  const std::string resolved = slurp(root / "runs/shaped/thesis/seed-1/config.resolved.yaml");
  EXPECT_NE(resolved.find("collision_ends_episode: true"), std::string::npos);
  EXPECT_NE(resolved.find("strategy: thesis"), std::string::npos);
  EXPECT_NE(slurp(root / "runs/sparse/hernav/seed-1/config.resolved.yaml").find("inputs: images_only"), std::string::npos);

  const YAML::Node results = YAML::LoadFile((root / "report" / "results.json").string());
  ASSERT_TRUE(results["configs"].IsSequence());
  ASSERT_EQ(results["configs"].size(), 3u);  // shaped x {thesis, hernav}, sparse x hernav
  EXPECT_EQ(results["runs_finished"].as<int>(), 3);
  EXPECT_EQ(results["base"].as<std::string>(), "tiny.yaml") << "the preset's name, not this machine's folder";
  EXPECT_FALSE(results["revision"].as<std::string>().empty());
  EXPECT_NE(results["command"].as<std::string>().find("experiment"), std::string::npos);
  int thesis = 0, ours = 0;
  std::map<std::string, std::string> cells;  // "name/rules" -> the Table A.4 cell the report gives it
  for (const auto& c : results["configs"]) {
    const std::string name = c["name"].as<std::string>(), rules = c["rules"].as<std::string>();
    thesis += rules == "thesis";
    ours += rules == "hernav";
    EXPECT_EQ(c["runs"].size(), 1u);
    EXPECT_EQ(c["runs"][0]["episodes"].as<int>(), 12);
    // Every number of the report is the run's own: what its eval-<set>/eval.json says, as
    // result.json passed it on; over one seed the mean is that seed's value and the spread 0.
    const fs::path run = root / "runs" / name / rules / "seed-1";
    const YAML::Node result = YAML::LoadFile((run / "result.json").string());
    const std::vector<std::string> sets = name == "shaped" ? std::vector<std::string>{"validation", "train", "test"}
                                                           : std::vector<std::string>{"validation", "train"};
    EXPECT_EQ(c["headline_set"].as<std::string>(), "validation") << name;
    EXPECT_EQ(c["mean"].size(), sets.size()) << name;
    EXPECT_EQ(result["evals"].size(), sets.size()) << name;
    for (const auto& set : sets) {
      const std::string where = name + "/" + rules + " on " + set;
      const YAML::Node eval = YAML::LoadFile((run / ("eval-" + set) / "eval.json").string());
      expect_consistent_eval(eval, 5, 30, where);
      for (const char* metric : kMetrics) {
        expect_same_number(result["evals"][set][metric], eval[metric], where + ": result.json " + metric);
        expect_same_number(c["runs"][0]["evals"][set][metric], eval[metric], where + ": results.json run " + metric);
        expect_same_number(c["mean"][set][metric], eval[metric], where + ": results.json mean " + metric);
      }
      EXPECT_DOUBLE_EQ(c["std"][set]["success_rate"].as<double>(), 0.0) << where;
      // Over one seed the pooled interval is the run's own, and it holds the rate.
      for (const char* rate : {"success_rate", "collision_rate", "timeout_rate"}) {
        const YAML::Node ci = eval[std::string(rate) + "_ci95"];
        ASSERT_TRUE(ci.IsSequence() && ci.size() == 2) << where << ": " << rate;
        EXPECT_LE(ci[0].as<double>(), eval[rate].as<double>()) << where << ": " << rate;
        EXPECT_GE(ci[1].as<double>(), eval[rate].as<double>()) << where << ": " << rate;
        EXPECT_LT(ci[0].as<double>(), ci[1].as<double>()) << where << ": " << rate;
        for (int k = 0; k < 2; ++k)
          EXPECT_DOUBLE_EQ(c["pooled_ci95"][set][rate][k].as<double>(), ci[k].as<double>()) << where << ": " << rate;
      }
    }
    const YAML::Node validation = YAML::LoadFile((run / "eval-validation" / "eval.json").string());
    EXPECT_DOUBLE_EQ(c["headline_success_mean"].as<double>(), validation["success_rate"].as<double>()) << name << "/" << rules;
    EXPECT_DOUBLE_EQ(c["headline_success_std"].as<double>(), 0.0) << name << "/" << rules;
    EXPECT_DOUBLE_EQ(c["headline_success_ci95"][1].as<double>(), validation["success_rate_ci95"][1].as<double>());
    // Each set drew the goals it names.
    EXPECT_EQ(validation["goals"].as<std::string>(), "validation");
    EXPECT_EQ(YAML::LoadFile((run / "eval-train" / "eval.json").string())["goals"].as<std::string>(), "train");
    if (name == "shaped") {
      EXPECT_EQ(YAML::LoadFile((run / "eval-test" / "eval.json").string())["goals"].as<std::string>(), "any");
    }
    cells[name + "/" + rules] = table_cell(validation);
  }
  EXPECT_EQ(thesis, 1);
  EXPECT_EQ(ours, 2);

  const std::string report = slurp(root / "report" / "report.md");
  EXPECT_NE(report.find("A tiny run of the test suite."), std::string::npos) << report;
  EXPECT_NE(report.find("- Rules: **thesis** = `task.collision_ends_episode=true` `rl.her.strategy=thesis`; **hernav** = "),
            std::string::npos)
      << report;
  // Table A.4's row shows the runs' own successes, under thesis rules and under hernav rules.
  EXPECT_NE(report.find("| 1 | shaped | 72 % | " + cells["shaped/thesis"] + " | " + cells["shaped/hernav"] + " | "),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("72 %"), std::string::npos) << report;  // the thesis's column
  EXPECT_NE(report.find("Generalisation"), std::string::npos) << report;
  EXPECT_NE(report.find("figures/shaped-hernav/learning_curves.png"), std::string::npos) << report;
  EXPECT_TRUE(fs::exists(root / "report" / "figures" / "shaped-hernav" / "learning_curves.png"));

  // A second call finds every run finished and only rewrites the report.
  const CommandRun second = hernav("experiment " + (dir_ / "two.yaml").string());
  ASSERT_EQ(second.exit_code, 0) << second.out;
  EXPECT_NE(second.out.find("3 of 3 runs finished (0 in this call"), std::string::npos) << second.out;
  const CommandRun list = hernav("experiment " + (dir_ / "two.yaml").string() + " --list");
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_EQ(list.out.find("to run"), std::string::npos) << list.out;

  // Each run's seconds are its run_calls.csv lines (one call, closed); the report sums them.
  double seconds = 0;
  for (const char* run : {"runs/shaped/thesis/seed-1", "runs/shaped/hernav/seed-1", "runs/sparse/hernav/seed-1"}) {
    std::istringstream calls(slurp(root / run / "run_calls.csv"));
    std::string header, line, extra;
    std::getline(calls, header);
    ASSERT_TRUE(std::getline(calls, line)) << run;
    EXPECT_FALSE(std::getline(calls, extra)) << run << ": one call worked on it";
    const double started = std::stod(line.substr(0, line.find(','))), ended = std::stod(line.substr(line.find(',') + 1));
    const double run_s = YAML::LoadFile((root / run / "result.json").string())["seconds"].as<double>();
    EXPECT_NEAR(run_s, ended - started, 1e-3) << run;
    seconds += run_s;
  }
  EXPECT_NEAR(YAML::LoadFile((root / "report" / "results.json").string())["runs_time_s"].as<double>(), seconds, 1e-2);
  // A report written by another build names the runs' revision beside its own.
  for (const char* run : {"runs/shaped/thesis/seed-1", "runs/shaped/hernav/seed-1", "runs/sparse/hernav/seed-1"})
    edit(root / run / "result.json", results["revision"].as<std::string>(), "2222222");
  ASSERT_EQ(hernav("experiment " + (dir_ / "two.yaml").string() + " --report-only").exit_code, 0);
  EXPECT_NE(slurp(root / "report" / "report.md").find("(this report); the runs': `2222222`"), std::string::npos);
  const YAML::Node rewritten = YAML::LoadFile((root / "report" / "results.json").string());
  ASSERT_EQ(rewritten["run_revisions"].size(), 1u);
  EXPECT_EQ(rewritten["run_revisions"][0].as<std::string>(), "2222222");
}

// Two shards started together on one folder: each runs exactly the runs `--list --shard` gives it,
// together they run every run once, and the report merges them. Then every way of mixing shards
// that would overlap or merge two experiments is refused with one line.
TEST_F(ExperimentTest, ShardsSplitTheRunsMergeTheReportAndRefuseToMix) {
  const std::string file = (dir_ / "two.yaml").string();
  const fs::path root = dir_ / "experiment";
  const std::set<std::string> all = listed_folders(hernav("experiment " + file + " --list").out);
  const std::set<std::string> first = listed_folders(hernav("experiment " + file + " --list --shard 1/2").out);
  const std::set<std::string> second = listed_folders(hernav("experiment " + file + " --list --shard 2/2").out);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(first.size() + second.size(), all.size());
  std::set<std::string> both = first;
  both.insert(second.begin(), second.end());
  EXPECT_EQ(both, all) << "the shards are disjoint and cover every run";

  CommandRun one, two;
  std::thread a([&] { one = hernav("experiment " + file + " --shard 1/2"); });
  std::thread b([&] { two = hernav("experiment " + file + " --shard 2/2"); });
  a.join();
  b.join();
  ASSERT_EQ(one.exit_code, 0) << one.out;
  ASSERT_EQ(two.exit_code, 0) << two.out;
  for (const auto& [shard, folders] : {std::pair{"1/2", first}, std::pair{"2/2", second}})
    for (const auto& folder : folders) {
      const YAML::Node result = YAML::LoadFile((fs::path(folder) / "result.json").string());
      EXPECT_EQ(result["shard"].as<std::string>(), shard) << folder;
    }
  const YAML::Node results = YAML::LoadFile((root / "report" / "results.json").string());
  EXPECT_EQ(results["runs_finished"].as<int>(), 3) << "the shard that finished last merged every run";
  EXPECT_EQ(results["calls"].as<int>(), 2);
  const YAML::Node plan = YAML::LoadFile((root / "shards.json").string());
  EXPECT_EQ(plan["count"].as<int>(), 2);
  EXPECT_EQ(plan["revision"].as<std::string>(), results["revision"].as<std::string>());
  const CommandRun again = hernav("experiment " + file + " --shard 1/2");
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("(0 in this call"), std::string::npos) << again.out;

  const auto refused = [&](const std::string& args, const std::string& says) {
    const CommandRun run = hernav("experiment " + file + " " + args);
    EXPECT_EQ(run.exit_code, 1) << args << ": " << run.out;
    EXPECT_NE(run.out.find(says), std::string::npos) << args << ": " << run.out;
  };
  refused("--shard 0/2", "I must be between 1 and N");
  refused("--shard 3/2", "I must be between 1 and N");
  refused("--shard 1/0", "I must be between 1 and N");
  refused("--shard two", "expected I/N");
  refused("--shard 1/2/3", "expected I/N");
  refused("--shard 1/3", "already split into 2 shards");
  refused("", "is split into shards");
  {
    const hernav::FolderLock whole(root, "experiment");  // a whole call holding the folder
    refused("--shard 1/2", "in use by hernav experiment (process " + std::to_string(::getpid()) + ")");
  }
  {
    const hernav::FolderLock same(root, "experiment --shard 2/2", hernav::LockMode::exclusive, ".shard-2-of-2.lock");
    refused("--shard 2/2", "in use by hernav experiment --shard 2/2");
  }
  edit(dir_ / "two.yaml", "notes: A tiny run", "notes: An edited tiny run");
  refused("--shard 1/2", "another experiment file");
  edit(dir_ / "two.yaml", "notes: An edited tiny run", "notes: A tiny run");
  const std::string revision = plan["revision"].as<std::string>();
  edit(root / "shards.json", revision, "0000000");
  refused("--shard 1/2", "run hernav revision 0000000");
  edit(root / "shards.json", "0000000", revision);
  // A run made by another build cannot be merged into the shards' report.
  const fs::path made_elsewhere = fs::path(*first.begin()) / "result.json";
  edit(made_elsewhere, revision, "1111111");
  refused("--report-only", "by hernav revision '1111111'");
}

// --shared-only prepares what every shard needs (a job array waits for it) and trains no agent.
TEST_F(ExperimentTest, SharedOnlyPreparesTheAutoencoderAndRunsNothing) {
  const CommandRun run = hernav("experiment " + (dir_ / "two.yaml").string() + " --shared-only");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("the shared dataset and autoencoder are ready"), std::string::npos) << run.out;
  const fs::path root = dir_ / "experiment";
  EXPECT_TRUE(fs::exists(root / "shared" / "ae_best.ckpt"));
  EXPECT_TRUE(fs::exists(root / "shared" / "dataset"));
  EXPECT_FALSE(fs::exists(root / "runs"));
  EXPECT_FALSE(fs::exists(root / "report"));
  // No call has run a run (as after shards that were all killed): the report says so, not "0 s".
  const CommandRun report = hernav("experiment " + (dir_ / "two.yaml").string() + " --report-only");
  ASSERT_EQ(report.exit_code, 0) << report.out;
  const std::string md = slurp(root / "report" / "report.md");
  EXPECT_NE(md.find("no call has ended yet"), std::string::npos) << md;
  EXPECT_EQ(md.find("summed over 0 call"), std::string::npos) << md;
}

// `mpirun -np 2 hernav experiment FILE`: each rank runs one shard on its own (not data-parallel
// training across the ranks), and the report merges both. ctest runs it as mpi.experiment_shards.
TEST(ExperimentMpi, EachRankRunsOneShard) {
  const char* mpirun = std::getenv("HERNAV_MPIRUN_COMMAND");
  if (!mpirun) GTEST_SKIP() << "run by ctest's mpi.experiment_shards (an MPI build with mpirun)";
  const fs::path dir = fs::temp_directory_path() / ("hernav_exp_mpi_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_tiny_preset(dir / "tiny.yaml", 1);
  std::ofstream(dir / "pair.yaml") << "base: tiny.yaml\n"
                                      "run_dir: " << (dir / "experiment").string() << "\n"
                                      "seeds: 2\n"
                                      "rules: {thesis: [], hernav: []}\n"
                                      "configs:\n"
                                      "  - {name: shaped, rules: [hernav]}\n";
  const CommandRun run = run_command(std::string(mpirun) + " " + HERNAV_BINARY + " experiment " + (dir / "pair.yaml").string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  std::set<std::string> shards;
  for (int seed : {1, 2}) {
    const fs::path folder = dir / "experiment" / "runs" / "shaped" / "hernav" / ("seed-" + std::to_string(seed));
    const YAML::Node result = YAML::LoadFile((folder / "result.json").string());
    shards.insert(result["shard"].as<std::string>());
    // Trained alone, as rank 0 of one: data-parallel training would have left rank 1's checkpoint.
    EXPECT_TRUE(fs::exists(folder / "agent_latest.ckpt")) << folder;
    EXPECT_FALSE(fs::exists(folder / "agent_latest.rank1.ckpt")) << folder;
  }
  EXPECT_EQ(shards, (std::set<std::string>{"1/2", "2/2"}));
  EXPECT_EQ(YAML::LoadFile((dir / "experiment" / "report" / "results.json").string())["runs_finished"].as<int>(), 2);
  fs::remove_all(dir);
}

// The scaling curve's machinery: agents on the first 1 and 3 generated rooms (made once, nested,
// categories in turn), each evaluated on the test rooms and the four bundled rooms; the report's
// generalisation table and plot over them.
TEST_F(ExperimentTest, GeneratedTrainingRoomsAreNestedAndReported) {
  std::ofstream(dir_ / "rooms.yaml") << "base: tiny.yaml\n"
                                        "run_dir: " << (dir_ / "scaling").string() << "\n"
                                        "seeds: 1\n"
                                        "generated_rooms: {seed: 7, categories: [bathroom, bedroom]}\n"
                                        "configs:\n"
                                        "  - {name: rooms-1, group: generalisation, rules: [hernav], train_scenes: generated,\n"
                                        "     train_rooms: 1, curve: rooms, evaluate: [test, bundled], set: [sim.pose_cache=false]}\n"
                                        "  - {name: rooms-3, group: generalisation, rules: [hernav], train_scenes: generated,\n"
                                        "     train_rooms: 3, curve: rooms, evaluate: [test, bundled], set: [sim.pose_cache=false]}\n";
  const CommandRun run = hernav("experiment " + (dir_ / "rooms.yaml").string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const fs::path root = dir_ / "scaling";
  // Two per category for the largest count, listed category by category in turn.
  std::istringstream list(slurp(root / "shared" / "rooms" / "rooms.txt"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(list, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u) << slurp(root / "shared" / "rooms" / "rooms.txt");
  EXPECT_EQ(lines[0], "seed=7 categories=bathroom,bedroom");
  EXPECT_EQ(lines[1].rfind("bathroom_", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("bedroom_", 0), 0u) << lines[2];
  EXPECT_EQ(lines[3].rfind("bathroom_", 0), 0u) << lines[3];
  EXPECT_NE(lines[1], lines[3]);
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_TRUE(fs::exists(root / "shared" / "rooms" / lines[i])) << lines[i];

  const YAML::Node results = YAML::LoadFile((root / "report" / "results.json").string());
  for (const auto& [name, rooms] : {std::pair{"rooms-1", 1}, std::pair{"rooms-3", 3}}) {
    const fs::path folder = root / "runs" / name / "hernav" / "seed-1";
    const YAML::Node result = YAML::LoadFile((folder / "result.json").string());
    EXPECT_EQ(result["train_scenes"].as<int>(), rooms) << name;
    // It trained on the first `rooms` of the list, and on nothing else.
    const YAML::Node resolved = YAML::LoadFile((folder / "config.resolved.yaml").string());
    ASSERT_EQ(resolved["sim"]["scenes"].size(), std::size_t(rooms)) << name;
    for (int i = 0; i < rooms; ++i)
      EXPECT_EQ(fs::path(resolved["sim"]["scenes"][i].as<std::string>()), root / "shared" / "rooms" / lines[i + 1]) << name;
    // Its training cost: the steps of train.csv's episodes.
    std::istringstream log(slurp(folder / "train.csv"));
    std::string line;
    std::getline(log, line);
    long steps = 0;
    while (std::getline(log, line)) {
      std::istringstream fields(line);
      std::string episode, ret, n;
      std::getline(fields, episode, ',');
      std::getline(fields, ret, ',');
      std::getline(fields, n, ',');
      steps += std::stol(n);
    }
    EXPECT_GT(steps, 0);
    EXPECT_EQ(result["train_steps"].as<long>(), steps) << name;
    for (const char* set : {"test", "bundled"}) {
      const YAML::Node eval = YAML::LoadFile((folder / (std::string("eval-") + set) / "eval.json").string());
      expect_consistent_eval(eval, 5, 30, std::string(name) + " on " + set);
      EXPECT_EQ(eval["goals"].as<std::string>(), "any") << name << " on " << set;
    }
    bool listed = false;
    for (const auto& c : results["configs"])
      if (c["name"].as<std::string>() == name) {
        listed = true;
        EXPECT_EQ(c["train_rooms"].as<int>(), rooms);
        EXPECT_EQ(c["curve"].as<std::string>(), "rooms");
        EXPECT_EQ(c["headline_set"].as<std::string>(), "test");
      }
    EXPECT_TRUE(listed) << name;
  }
  const std::string report = slurp(root / "report" / "report.md");
  EXPECT_NE(report.find("bundled success"), std::string::npos) << report;
  EXPECT_EQ(report.find("**thesis**"), std::string::npos) << "no configuration runs under the thesis's rules";
  EXPECT_NE(report.find("- Rules: **hernav** ="), std::string::npos) << report;
  EXPECT_NE(report.find("![Success against training rooms](generalisation.png)"), std::string::npos) << report;
  EXPECT_TRUE(fs::exists(root / "report" / "generalisation.png"));
}

// Room sets no agent trains on, each from its own seed, with episodes drawn once into a file that
// every run plays; the report's bootstrap table and paired differences; the sealed test set.
TEST_F(ExperimentTest, RoomSetsArePlayedFromOneEpisodesFileAndReportedWithIntervals) {
  std::ofstream(dir_ / "sets.yaml") << "base: tiny.yaml\n"
                                       "run_dir: " << (dir_ / "sets").string() << "\n"
                                       "seeds: 2\n"
                                       "generated_rooms: {seed: 7, categories: [bathroom]}\n"
                                       "room_sets:\n"
                                       "  validation: {seed: 5, rooms: 2}\n"
                                       "  test: {seed: 6, rooms: 2}\n"
                                       "  episodes: {per_room: 3, bin_edges_m: [0.5, 1.0]}\n"
                                       "  development: [" << HERNAV_SOURCE_DIR << "/scenes/bathroom/scene.yaml]\n"
                                       "configs:\n"
                                       "  - {name: base, rules: [hernav], evaluate: [validation-rooms, development-rooms],\n"
                                       "     set: [sim.pose_cache=false]}\n"
                                       "  - {name: compass, rules: [hernav], evaluate: [validation-rooms],\n"
                                       "     set: [sim.pose_cache=false, rl.goal_frame=agent]}\n";
  const CommandRun run = hernav("experiment " + (dir_ / "sets.yaml").string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const fs::path root = dir_ / "sets";
  const fs::path file = root / "shared" / "episodes-validation-rooms.json";
  ASSERT_TRUE(fs::exists(file));
  const YAML::Node episodes = YAML::LoadFile(file.string());
  EXPECT_EQ(episodes["episodes"].size(), 6u);
  EXPECT_EQ(slurp(root / "shared" / "rooms-validation" / "rooms.txt").rfind("seed=5 categories=bathroom", 0), 0u);
  // Every run played that file: the same episodes, one row each.
  const std::string crc = hernav::task::crc32_hex(file);
  for (const char* name : {"base", "compass"})
    for (int seed = 1; seed <= 2; ++seed) {
      const fs::path eval = root / "runs" / name / "hernav" / ("seed-" + std::to_string(seed)) / "eval-validation-rooms";
      const YAML::Node json = YAML::LoadFile((eval / "eval.json").string());
      EXPECT_EQ(json["episodes_file"]["crc32"].as<std::string>(), crc) << name << seed;
      EXPECT_EQ(json["episodes"].as<int>(), 6);
      EXPECT_TRUE(json["collisions_not_fatal"]["success_rate"]) << name << seed;
      EXPECT_TRUE(fs::exists(eval / "episodes.csv"));
    }
  const YAML::Node results = YAML::LoadFile((root / "report" / "results.json").string());
  // Development rooms (hand-made rooms that choices may use) are played from their own file,
  // unsealed, and reported as a set of their own.
  ASSERT_EQ(results["episode_sets"].size(), 3u);
  const YAML::Node development = results["episode_sets"][2];
  EXPECT_EQ(development["set"].as<std::string>(), "development-rooms");
  EXPECT_FALSE(development["final"].as<bool>());
  EXPECT_EQ(development["episodes"].as<int>(), 6);  // 3 episodes x 2 seeds
  EXPECT_EQ(YAML::LoadFile((root / "shared" / "episodes-development-rooms.json").string())["episodes"].size(), 3u);
  const YAML::Node compass = results["episode_sets"][1];
  EXPECT_EQ(compass["name"].as<std::string>(), "compass");
  EXPECT_EQ(compass["episodes"].as<int>(), 12);
  EXPECT_FALSE(compass["final"].as<bool>());
  const double low = compass["success_ci95"][0].as<double>(), high = compass["success_ci95"][1].as<double>();
  EXPECT_LE(low, compass["success"].as<double>());
  EXPECT_GE(high, compass["success"].as<double>());
  const double difference = compass["success_difference"].as<double>();
  EXPECT_NEAR(difference, compass["success"].as<double>() - results["episode_sets"][0]["success"].as<double>(), 1e-5);
  const std::string report = slurp(root / "report" / "report.md");
  EXPECT_NE(report.find("## validation-rooms: rates over rooms and seeds"), std::string::npos) << report;

  // The test set stays sealed unless the call opens it; a set may not share another's seed.
  std::ofstream(dir_ / "sealed.yaml") << "base: tiny.yaml\nrun_dir: " << (dir_ / "sealed").string()
                                      << "\nroom_sets: {test: {seed: 6, rooms: 1}}\n"
                                         "configs:\n  - {name: a, rules: [hernav], evaluate: [test-rooms]}\n";
  const CommandRun sealed = hernav("experiment " + (dir_ / "sealed.yaml").string());
  EXPECT_EQ(sealed.exit_code, 1);
  EXPECT_NE(sealed.out.find("the sealed test set: it is opened once, for the final claim (--open-test-set)"),
            std::string::npos) << sealed.out;
  EXPECT_FALSE(fs::exists(dir_ / "sealed" / "shared"));
  // The hand-made test rooms are sealed as well.
  std::ofstream(dir_ / "hand.yaml") << "base: tiny.yaml\nrun_dir: " << (dir_ / "hand").string()
                                    << "\nroom_sets: {hand_made: [" << HERNAV_SOURCE_DIR
                                    << "/scenes/kitchen/scene.yaml]}\n"
                                       "configs:\n  - {name: a, rules: [hernav], evaluate: [hand-made-rooms]}\n";
  const CommandRun hand = hernav("experiment " + (dir_ / "hand.yaml").string());
  EXPECT_EQ(hand.exit_code, 1);
  EXPECT_NE(hand.out.find("evaluates hand-made-rooms, the sealed test set"), std::string::npos) << hand.out;
  std::ofstream(dir_ / "same.yaml") << "base: tiny.yaml\nrun_dir: " << (dir_ / "same").string()
                                    << "\ngenerated_rooms: {seed: 6}\nroom_sets: {test: {seed: 6, rooms: 1}}\n"
                                       "configs:\n  - {name: a, rules: [hernav]}\n";
  const CommandRun same = hernav("experiment " + (dir_ / "same.yaml").string() + " --list");
  EXPECT_EQ(same.exit_code, 1);
  EXPECT_NE(same.out.find("the two sets would share rooms"), std::string::npos) << same.out;
}

TEST_F(ExperimentTest, BadGeneratedRoomsGiveOneClearError) {
  const auto refused = [&](const std::string& body, const std::string& says, const std::string& args = " --list") {
    std::ofstream(dir_ / "bad.yaml") << "base: tiny.yaml\nrun_dir: " << (dir_ / "bad").string() << "\n" << body;
    const CommandRun run = hernav("experiment " + (dir_ / "bad.yaml").string() + args);
    EXPECT_EQ(run.exit_code, 1) << body << run.out;
    EXPECT_NE(run.out.find(says), std::string::npos) << body << run.out;
  };
  refused("configs:\n  - {name: a, train_scenes: generated}\n", "train_scenes: generated needs the number of rooms");
  refused("configs:\n  - {name: a, train_rooms: 10}\n", "only with train_scenes: generated");
  refused("configs:\n  - {name: a, curve: rooms}\n", "need train_scenes: generated");
  refused("configs:\n  - {name: a, evaluate: [unseen]}\n", "is not one of validation, train, test, bundled");
  refused("configs:\n  - {name: a, evaluate: [hand-made-rooms]}\n", "hand-made-rooms needs room_sets.hand_made");
  refused("configs:\n  - {name: a, evaluate: [development-rooms]}\n", "development-rooms needs room_sets.development");
  refused("generated_rooms: {categories: [garage]}\nconfigs:\n  - {name: a}\n", "unknown category 'garage'");
  // The tiny preset's dataset generates its test room with seed 3; refused before any work.
  refused("generated_rooms: {seed: 3}\nconfigs:\n  - {name: a, train_scenes: generated, train_rooms: 2}\n",
          "the agents would train on the test rooms", "");
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "shared"));
}

// The studies' experiment files (experiments/<study>/) stay readable and plan the runs their
// READMEs describe.
TEST(BundledExperiments, LoadAndPlan) {
  for (const auto& [file, runs] :
       {std::pair{"experiments/table-a4/config.yaml", 44}, std::pair{"experiments/room-scaling/config.yaml", 18},
        std::pair{"experiments/generalisation/config.yaml", 57}, std::pair{"experiments/generalisation/final.yaml", 4},
        std::pair{"experiments/generalisation/confirm.yaml", 3},
        std::pair{"experiments/generalisation/near-field.yaml", 4},
        std::pair{"experiments/generalisation/collision-depth.yaml", 3},
        std::pair{"experiments/generalisation/collision-depth-45.yaml", 1},
        std::pair{"experiments/generalisation/final-second.yaml", 4},
        std::pair{"experiments/generalisation/confirm-second.yaml", 3},
        std::pair{"experiments/generalisation/visit-memory.yaml", 2},
        std::pair{"experiments/generalisation/visit-memory-oracle.yaml", 2},
        std::pair{"experiments/generalisation/confirm-second-more.yaml", 5},
        std::pair{"experiments/generalisation/confirm-visits.yaml", 3},
        std::pair{"experiments/generalisation/near-field-seeds.yaml", 3},
        std::pair{"experiments/generalisation/map-way.yaml", 2},
        std::pair{"experiments/generalisation/final-third.yaml", 5},
        std::pair{"experiments/generalisation/confirm-way.yaml", 3},
        std::pair{"experiments/generalisation/confirm-way-more.yaml", 5}, std::pair{"configs/general.yaml", 1}}) {
    const CommandRun run = hernav(std::string("experiment ") + HERNAV_SOURCE_DIR + "/" + file + " --list");
    ASSERT_EQ(run.exit_code, 0) << file << ": " << run.out;
    EXPECT_EQ(listed_folders(run.out).size(), std::size_t(runs)) << file;
  }
}

TEST_F(ExperimentTest, BadFilesGiveOneClearError) {
  std::ofstream(dir_ / "dup.yaml") << "base: tiny.yaml\nconfigs:\n  - {name: a}\n  - {name: a}\n";
  CommandRun run = hernav("experiment " + (dir_ / "dup.yaml").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("'a' appears twice"), std::string::npos) << run.out;
  std::ofstream(dir_ / "rules.yaml") << "base: tiny.yaml\nconfigs:\n  - {name: a, rules: [mine]}\n";
  run = hernav("experiment " + (dir_ / "rules.yaml").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("'mine' is not one of thesis, hernav"), std::string::npos) << run.out;
  std::ofstream(dir_ / "old.yaml") << "base: tiny.yaml\nconfigs:\n  - {name: a, evaluate: [held-out]}\n";
  run = hernav("experiment " + (dir_ / "old.yaml").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("'held-out' is now called 'test'"), std::string::npos) << run.out;
  std::ofstream(dir_ / "key.yaml") << "base: tiny.yaml\nconfigs:\n  - {name: a, set: [rl.no_such_key=1]}\n";
  run = hernav("experiment " + (dir_ / "key.yaml").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("configuration 'a'"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("no_such_key"), std::string::npos) << run.out;
  std::ofstream(dir_ / "nobase.yaml") << "base: missing.yaml\nconfigs:\n  - {name: a}\n";
  run = hernav("experiment " + (dir_ / "nobase.yaml").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("file not found"), std::string::npos) << run.out;
}

}  // namespace
