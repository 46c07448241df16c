// `hernav experiment` end to end on a tiny two-configuration, one-seed file: the runs, the
// resumption (a second call runs nothing), results.json and report.md.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../app/hernav_command.hpp"

namespace {

namespace fs = std::filesystem;

using hernav::test::CommandRun;
using hernav::test::hernav;

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ExperimentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hernav_exp_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A tiny preset: the 2.4 m test room at 32x32, a small autoencoder, a few short episodes.
    std::ofstream(dir_ / "tiny.yaml") << "threads: 2\n"
                                         "sim:\n"
                                         "  scenes: [" << HERNAV_TEST_DATA << "/small_room/scene.yaml]\n"
                                         "  max_steps: 30\n"
                                         "  camera: {width: 32, height: 32}\n"
                                         "dataset:\n"
                                         "  frames_per_scene: 24\n"
                                         "  generated: {train_per_category: 0, val_per_category: 1, categories: [bathroom], seed: 3}\n"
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
    std::ofstream(dir_ / "two.yaml") << "base: tiny.yaml\n"
                                        "run_dir: " << (dir_ / "experiment").string() << "\n"
                                        "seeds: 1\n"
                                        "notes: A tiny run of the test suite.\n"
                                        "rules:\n"
                                        "  thesis: [sim.collision_ends_episode=true, rl.her.strategy=thesis]\n"
                                        "  hernav: [sim.collision_ends_episode=false, rl.her.strategy=future]\n"
                                        "configs:\n"
                                        "  - {name: shaped, row: '1', set: [rl.reward.kind=shaped], thesis_success: 0.72,\n"
                                        "     target: 0.95, evaluate: [train, held-out]}\n"
                                        "  - {name: sparse, row: '2', rules: [hernav], set: [rl.reward.kind=sparse, rl.inputs=images_only]}\n";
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
  EXPECT_TRUE(fs::exists(root / "runs/shaped/hernav/seed-1/eval-held-out/eval.json"));
  EXPECT_FALSE(fs::exists(root / "runs/sparse/hernav/seed-1/eval-held-out"));
  // Each run followed its rules and configuration.
  const std::string resolved = slurp(root / "runs/shaped/thesis/seed-1/config.resolved.yaml");
  EXPECT_NE(resolved.find("collision_ends_episode: true"), std::string::npos);
  EXPECT_NE(resolved.find("strategy: thesis"), std::string::npos);
  EXPECT_NE(slurp(root / "runs/sparse/hernav/seed-1/config.resolved.yaml").find("inputs: images_only"), std::string::npos);

  const YAML::Node results = YAML::LoadFile((root / "report" / "results.json").string());
  ASSERT_TRUE(results["configs"].IsSequence());
  ASSERT_EQ(results["configs"].size(), 3u);  // shaped x {thesis, hernav}, sparse x hernav
  EXPECT_EQ(results["runs_finished"].as<int>(), 3);
  EXPECT_FALSE(results["revision"].as<std::string>().empty());
  EXPECT_NE(results["command"].as<std::string>().find("experiment"), std::string::npos);
  int thesis = 0, ours = 0;
  for (const auto& c : results["configs"]) {
    const std::string rules = c["rules"].as<std::string>();
    thesis += rules == "thesis";
    ours += rules == "hernav";
    const double success = c["val_success_mean"].as<double>();
    EXPECT_GE(success, 0.0);
    EXPECT_LE(success, 1.0);
    EXPECT_EQ(c["runs"].size(), 1u);
    EXPECT_EQ(c["runs"][0]["episodes"].as<int>(), 12);
    // The mean over one seed is that seed's value.
    EXPECT_DOUBLE_EQ(c["runs"][0]["evals"]["train"]["success_rate"].as<double>(), success);
  }
  EXPECT_EQ(thesis, 1);
  EXPECT_EQ(ours, 2);

  const std::string report = slurp(root / "report" / "report.md");
  EXPECT_NE(report.find("A tiny run of the test suite."), std::string::npos) << report;
  EXPECT_NE(report.find("| 1 | shaped"), std::string::npos) << report;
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
