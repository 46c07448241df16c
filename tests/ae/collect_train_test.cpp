// collect and train-ae on the small test room: determinism, the split by scene, rooms loaded ahead
// drawing their own views, learning, resuming with the optimiser state, and one clear error for
// each kind of bad input.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <regex>
#include <string>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/ae/collect.hpp"
#include "hernav/ae/frame_dataset.hpp"
#include "hernav/ae/trainer.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/sim/env.hpp"
#include "../support/error_message.hpp"
#include "ae_test_support.hpp"

namespace hernav {
namespace {

using test::AeRun;

TEST(Collect, IsDeterministicAndSplitsByScene) {
  AeRun a("collect_a"), b("collect_b");
  const auto sa = ae::collect(a.dataset, a.sim, a.task, a.dir, 7);
  ae::collect(b.dataset, b.sim, b.task, b.dir, 7);
  EXPECT_EQ(sa.train_frames, 48u);
  EXPECT_EQ(sa.test_frames, 48u);
  EXPECT_EQ(read_file(ae::split_file(a.data_dir(), "train")), read_file(ae::split_file(b.data_dir(), "train")));
  const auto train = ae::FrameDataset::load(ae::split_file(a.data_dir(), "train"));
  const auto test = ae::FrameDataset::load(ae::split_file(a.data_dir(), "test"));
  ASSERT_EQ(train.scenes.size(), 1u);
  ASSERT_EQ(test.scenes.size(), 1u);
  EXPECT_NE(train.scenes[0], test.scenes[0]);
  EXPECT_NE(train.scenes[0].find("small_room"), std::string::npos);
  EXPECT_NE(test.scenes[0].find("bathroom"), std::string::npos);
  EXPECT_EQ(train.width, 32);
  EXPECT_TRUE(std::filesystem::exists(a.data_dir() / "manifest.csv"));
  EXPECT_NE(read_file(a.data_dir() / "manifest.csv").find(",test,"), std::string::npos);
  // A dataset collected before the test rooms were named so has val.frames: still its test split.
  std::filesystem::rename(ae::split_file(a.data_dir(), "test"), a.data_dir() / "val.frames");
  EXPECT_EQ(ae::split_file(a.data_dir(), "test"), a.data_dir() / "val.frames");
  EXPECT_EQ(ae::FrameDataset::load(ae::split_file(a.data_dir(), "test")).size(), test.size());
}

// Rooms load ahead of their turn and share one GL device: each frame must still be its room's
// view at its recorded pose, as an env of that room alone draws it, and a room that fails to load
// stops collect with its own error.
TEST(Collect, EachRoomsFramesAreItsViewsWhenRoomsLoadAhead) {
  AeRun a("collect_rooms");
  const auto scenes = std::filesystem::path(HERNAV_SOURCE_DIR) / "scenes";
  a.sim.scenes.push_back(config::Path{(scenes / "kitchen" / "scene.yaml").string()});
  a.sim.scenes.push_back(config::Path{(scenes / "living_room" / "scene.yaml").string()});
  a.dataset.frames_per_scene = 12;
  ae::collect(a.dataset, a.sim, a.task, a.dir, 3);
  const auto train = ae::FrameDataset::load(ae::split_file(a.data_dir(), "train"));
  ASSERT_EQ(train.scenes.size(), 3u);
  ASSERT_EQ(train.size(), 36u);
  for (std::size_t room = 0; room < train.scenes.size(); ++room) {
    sim::SimConfig alone = a.sim;
    alone.scenes = {config::Path{train.scenes[room]}};
    alone.pose_cache = false;
    sim::Env env(alone);
    for (std::size_t k = room * 12; k < room * 12 + 12; ++k) {
      ASSERT_EQ(train.scene[k], static_cast<int>(room));
      const sim::FrameView view = env.frames(0).frame(train.pose[k]);
      ASSERT_EQ(view.bytes(), train.frame_bytes());
      EXPECT_EQ(std::memcmp(view.rgb, train.frame(k), view.bytes()), 0) << "frame " << k << " of " << train.scenes[room];
    }
  }
  AeRun b("collect_broken_room");
  b.sim.scenes.push_back(config::Path{(scenes / "kitchen" / "scene.yaml").string()});
  b.sim.scenes.push_back(config::Path{(b.dir / "missing" / "scene.yaml").string()});
  const std::string e = test::error_message([&] { ae::collect(b.dataset, b.sim, b.task, b.dir, 3); });
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
  EXPECT_FALSE(std::filesystem::exists(ae::split_file(b.data_dir(), "train")));
}

TEST(Collect, RefusesToReplaceADatasetSilently) {
  AeRun s("collect_twice");
  ae::collect(s.dataset, s.sim, s.task, s.dir, 1);
  const std::string e = test::error_message([&] { ae::collect(s.dataset, s.sim, s.task, s.dir, 2); });
  EXPECT_NE(e.find("a dataset is already there"), std::string::npos) << e;
  s.dataset.overwrite = true;
  EXPECT_NO_THROW(ae::collect(s.dataset, s.sim, s.task, s.dir, 2));
}

TEST(Collect, NeedsTestScenesThatDifferFromTraining) {
  AeRun s("collect_split");
  s.dataset.test_scenes = s.sim.scenes;
  EXPECT_NE(test::error_message([&] { ae::collect(s.dataset, s.sim, s.task, s.dir, 1); }).find("in both the training and the test split"),
            std::string::npos);
  s.dataset.test_scenes.clear();
  EXPECT_NE(test::error_message([&] { ae::collect(s.dataset, s.sim, s.task, s.dir, 1); }).find("no test scenes"), std::string::npos);
}

TEST(TrainAe, BadInputsGiveClearErrors) {
  AeRun s("bad");
  // No dataset yet.
  EXPECT_NE(test::error_message([&] { ae::train_autoencoder(s.ae, s.data_dir(), s.dir, 1); }).find("dataset not found"),
            std::string::npos);
  ae::collect(s.dataset, s.sim, s.task, s.dir, 1);
  // A damaged frame file.
  const auto train_file = ae::split_file(s.data_dir(), "train");
  std::string bytes = read_file(train_file);
  bytes[bytes.size() / 2] ^= 0x5a;
  write_file_atomic(train_file, bytes);
  EXPECT_NE(test::error_message([&] { ae::FrameDataset::load(train_file); }).find("checksum"), std::string::npos);
  // A truncated one.
  write_file_atomic(train_file, bytes.substr(0, bytes.size() / 3));
  EXPECT_NE(test::error_message([&] { ae::FrameDataset::load(train_file); }), "");
  // A checkpoint from another architecture.
  ae::Autoencoder<float> other_model(s.ae.model, 1);
  nn::Checkpoint c;
  ae::put_model(c, other_model, ae::Normalizer());
  ae::ModelConfig changed = s.ae.model;
  changed.latent = 24;
  ae::Autoencoder<float> model(changed, 1);
  const std::string e = test::error_message([&] { ae::get_model(c, "old.ckpt", model); });
  EXPECT_NE(e.find("old.ckpt: made for a different autoencoder architecture"), std::string::npos) << e;
  EXPECT_NE(e.find("latent: 16, 24"), std::string::npos) << e;
  // A checkpoint whose architecture text an older writer made ("[4.0, 8.0, ...]") still loads.
  nn::Checkpoint older;
  ae::put_model(older, other_model, ae::Normalizer());
  const std::string text = older.get_text("ae.architecture");
  const std::string rewritten = std::regex_replace(text, std::regex("([0-9])([,\\]])"), "$1.0$2");
  ASSERT_NE(rewritten, text) << text;
  older.put_text("ae.architecture", rewritten);
  ae::Autoencoder<float> same(s.ae.model, 1);
  EXPECT_NO_THROW(ae::get_model(older, "older.ckpt", same)) << rewritten;
  // One written before `linear_path` existed is a model without it, and only that.
  const std::string before_key = std::regex_replace(text, std::regex("linear_path: false[^\\n]*\\n"), "");
  ASSERT_NE(before_key, text) << text;
  older.put_text("ae.architecture", before_key);
  EXPECT_NO_THROW(ae::get_model(older, "older.ckpt", same)) << before_key;
  ae::ModelConfig linear = s.ae.model;
  linear.linear_path = true;
  ae::Autoencoder<float> with_path(linear, 1);
  EXPECT_NE(test::error_message([&] { ae::get_model(older, "older.ckpt", with_path); }).find("linear_path: false, true"),
            std::string::npos);
}

}  // namespace
}  // namespace hernav
