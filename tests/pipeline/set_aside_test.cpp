// A stage that starts from scratch moves the previous run's files of its own and later stages
// aside, keeps what no stage made (the dataset, the config, a user's notes), and a move that was
// cut short is finished before a stage decides whether to resume.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "hernav/pipeline/set_aside.hpp"

namespace hernav {
namespace {

namespace fs = std::filesystem;
using pipeline::Stage;

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

class SetAsideTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hernav_aside_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "dataset");
    fs::create_directories(dir_ / "eval");
    for (const char* file : {"dataset/train.frames", "config.resolved.yaml", ".hernav.lock", "ae_latest.ckpt",
                             "ae_best.ckpt", "ae_summary.json", "recon_test.png", "agent_latest.ckpt", "train.csv",
                             "eval/eval.json", "notes.txt"})
      std::ofstream(dir_ / file) << file;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SetAsideTest, AutoencoderFromScratchMovesItsFilesAndTheAgentsKeepsDatasetAndConfig) {
  const fs::path moved = pipeline::set_aside_outputs(dir_, Stage::train_ae);
  ASSERT_FALSE(moved.empty());
  EXPECT_EQ(moved.parent_path(), dir_);
  EXPECT_TRUE(moved.filename().string().starts_with("previous-")) << moved;
  EXPECT_EQ(names_in(moved), (std::set<std::string>{"ae_latest.ckpt", "ae_best.ckpt", "ae_summary.json",
                                                    "recon_test.png", "agent_latest.ckpt", "train.csv", "eval"}));
  EXPECT_EQ(names_in(dir_), (std::set<std::string>{"dataset", "config.resolved.yaml", ".hernav.lock", "notes.txt",
                                                   moved.filename().string()}));
  std::ifstream kept(moved / "ae_best.ckpt");
  std::string content;
  kept >> content;
  EXPECT_EQ(content, "ae_best.ckpt") << "moved, not rewritten";
}

TEST_F(SetAsideTest, AgentFromScratchKeepsTheAutoencoder) {
  const fs::path moved = pipeline::set_aside_outputs(dir_, Stage::train);
  ASSERT_FALSE(moved.empty());
  EXPECT_EQ(names_in(moved), (std::set<std::string>{"agent_latest.ckpt", "train.csv", "eval"}));
  for (const char* file : {"ae_latest.ckpt", "ae_best.ckpt", "ae_summary.json", "recon_test.png", "dataset"})
    EXPECT_TRUE(fs::exists(dir_ / file)) << file;
  // A second fresh start finds nothing of its own to move, and leaves the first set-aside alone.
  EXPECT_TRUE(pipeline::set_aside_outputs(dir_, Stage::train).empty());
  EXPECT_TRUE(fs::exists(moved / "agent_latest.ckpt"));
}

TEST_F(SetAsideTest, AMoveCutShortIsFinishedUnderTheRuleOfTheStageThatBeganItBeforeAnyResume) {
  // train-ae's move was killed after its first file: ae_latest.ckpt is in the staging folder.
  // `train` would have resumed from agent_latest.ckpt; it must not, since the run it continues
  // was being set aside.
  const fs::path staging = dir_ / ".previous-20260101-000000.train-ae.partial";
  fs::create_directory(staging);
  fs::rename(dir_ / "ae_latest.ckpt", staging / "ae_latest.ckpt");
  EXPECT_TRUE(pipeline::settle_run_folder(dir_, Stage::train, /*resume=*/true, dir_ / "agent_latest.ckpt"))
      << "resumed a run that was being set aside";
  const fs::path finished = dir_ / "previous-20260101-000000";
  ASSERT_TRUE(fs::exists(finished)) << "the cut-short move was not finished";
  EXPECT_FALSE(fs::exists(staging));
  for (const char* file : {"ae_latest.ckpt", "ae_best.ckpt", "agent_latest.ckpt", "eval"})
    EXPECT_TRUE(fs::exists(finished / file)) << file;
  EXPECT_FALSE(fs::exists(dir_ / "ae_best.ckpt")) << "an old encoder stayed beside no checkpoint of its own run";
  EXPECT_TRUE(fs::exists(dir_ / "notes.txt"));
}

// Found by the fault-injection test: a write killed between its temporary file and the rename
// left eval.csv.tmp<pid> behind for good.
TEST_F(SetAsideTest, TemporariesOfKilledWritesAreRemovedBeforeAStage) {
  for (const char* file : {"eval.csv.tmp4409", "eval/eval.json.tmp12", "ae_latest.ckpt.tmp7"}) std::ofstream(dir_ / file) << "x";
  fs::create_directories(dir_ / "previous-1");
  std::ofstream(dir_ / "previous-1" / "train.csv.tmp5") << "x";
  std::ofstream(dir_ / "notes.tmp") << "x";  // no pid: not ours
  pipeline::settle_run_folder(dir_, Stage::train, /*resume=*/true, dir_ / "agent_latest.ckpt");
  for (const char* file : {"eval.csv.tmp4409", "eval/eval.json.tmp12", "ae_latest.ckpt.tmp7"})
    EXPECT_FALSE(fs::exists(dir_ / file)) << file;
  EXPECT_TRUE(fs::exists(dir_ / "previous-1" / "train.csv.tmp5")) << "a set-aside run is left as it was";
  EXPECT_TRUE(fs::exists(dir_ / "notes.tmp"));
  EXPECT_TRUE(fs::exists(dir_ / "agent_latest.ckpt")) << "resumed: nothing else moved";
}

TEST_F(SetAsideTest, AResumingStageMovesNothing) {
  EXPECT_FALSE(pipeline::settle_run_folder(dir_, Stage::train_ae, /*resume=*/true, dir_ / "ae_latest.ckpt"));
  for (const char* file : {"ae_latest.ckpt", "ae_best.ckpt", "agent_latest.ckpt", "train.csv", "eval"})
    EXPECT_TRUE(fs::exists(dir_ / file)) << file;
  // With nothing to resume from it starts from scratch, and sets the rest aside.
  fs::remove(dir_ / "ae_latest.ckpt");
  EXPECT_TRUE(pipeline::settle_run_folder(dir_, Stage::train_ae, /*resume=*/true, dir_ / "ae_latest.ckpt"));
  EXPECT_FALSE(fs::exists(dir_ / "ae_best.ckpt"));
}

}  // namespace
}  // namespace hernav
