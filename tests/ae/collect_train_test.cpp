// collect and train-ae on the small test room: determinism, the split by scene, learning,
// resuming with the optimiser state, and one clear error for each kind of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/ae/collect.hpp"
#include "hernav/ae/frame_dataset.hpp"
#include "hernav/ae/trainer.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"

namespace hernav {
namespace {

struct AeRun {
  std::filesystem::path dir;
  sim::SimConfig sim;
  ae::DatasetConfig dataset;
  ae::AeConfig ae;
  explicit AeRun(const std::string& name) {
    dir = std::filesystem::temp_directory_path() / ("hernav_ae_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto data = std::filesystem::path(HERNAV_TEST_DATA);
    sim.scenes = {config::Path{(data / "small_room" / "scene.yaml").string()}};
    sim.camera.width = sim.camera.height = 32;
    dataset.frames_per_scene = 48;
    dataset.val_scenes = {config::Path{(std::filesystem::path(HERNAV_SOURCE_DIR) / "scenes/bathroom/scene.yaml").string()}};
    ae.model.resolution = 32;
    ae.model.latent = 16;
    ae.model.bottleneck_channels = 4;
    ae.model.encoder_widths = {4, 8, 8, 8, 8, 8};
    ae.model.encoder_strides = {2, 2, 2, 2, 1, 1};
    ae.model.decoder_widths = {8, 8, 8, 8, 4, 3};
    ae.model.decoder_strides = {2, 2, 2, 2, 1, 1};
    ae.train.batch_size = 16;
    ae.train.eval_every = 50;
    ae.train.checkpoint_every = 50;
    ae.train.learning_rate = 3e-3;
  }
  ~AeRun() { std::filesystem::remove_all(dir); }
  std::filesystem::path data_dir() const { return ae::dataset_dir(dataset, dir); }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Collect, IsDeterministicAndSplitsByScene) {
  AeRun a("collect_a"), b("collect_b");
  const auto sa = ae::collect(a.dataset, a.sim, a.dir, 7);
  ae::collect(b.dataset, b.sim, b.dir, 7);
  EXPECT_EQ(sa.train_frames, 48u);
  EXPECT_EQ(sa.val_frames, 48u);
  EXPECT_EQ(read_file(ae::split_file(a.data_dir(), "train")), read_file(ae::split_file(b.data_dir(), "train")));
  const auto train = ae::FrameDataset::load(ae::split_file(a.data_dir(), "train"));
  const auto val = ae::FrameDataset::load(ae::split_file(a.data_dir(), "val"));
  ASSERT_EQ(train.scenes.size(), 1u);
  ASSERT_EQ(val.scenes.size(), 1u);
  EXPECT_NE(train.scenes[0], val.scenes[0]);
  EXPECT_NE(train.scenes[0].find("small_room"), std::string::npos);
  EXPECT_NE(val.scenes[0].find("bathroom"), std::string::npos);
  EXPECT_EQ(train.width, 32);
  EXPECT_TRUE(std::filesystem::exists(a.data_dir() / "manifest.csv"));
}

TEST(Collect, RefusesToReplaceADatasetSilently) {
  AeRun s("collect_twice");
  ae::collect(s.dataset, s.sim, s.dir, 1);
  const std::string e = error_of([&] { ae::collect(s.dataset, s.sim, s.dir, 2); });
  EXPECT_NE(e.find("a dataset is already there"), std::string::npos) << e;
  s.dataset.overwrite = true;
  EXPECT_NO_THROW(ae::collect(s.dataset, s.sim, s.dir, 2));
}

TEST(Collect, NeedsValidationScenesThatDifferFromTraining) {
  AeRun s("collect_split");
  s.dataset.val_scenes = s.sim.scenes;
  EXPECT_NE(error_of([&] { ae::collect(s.dataset, s.sim, s.dir, 1); }).find("in both the training and the validation split"),
            std::string::npos);
  s.dataset.val_scenes.clear();
  EXPECT_NE(error_of([&] { ae::collect(s.dataset, s.sim, s.dir, 1); }).find("no validation scenes"), std::string::npos);
}

TEST(TrainAe, LowersTheLossAndResumesWithTheSameOptimiserState) {
  AeRun s("train");
  s.dataset.frames_per_scene = 64;
  ae::collect(s.dataset, s.sim, s.dir, 3);
  s.ae.train.iterations = 400;
  const auto full = ae::train_autoencoder(s.ae, s.data_dir(), s.dir, 11);
  std::ifstream csv(s.dir / "ae_loss.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "iteration,train_loss,val_loss");
  double first_loss = 0;  // mean of the first 10 iterations
  for (int k = 0; k < 10 && std::getline(csv, row); ++k) first_loss += std::stod(row.substr(row.find(',') + 1)) / 10;
  EXPECT_LE(full.final_train_loss, 0.5 * first_loss) << "first " << first_loss << ", last " << full.final_train_loss;
  for (const char* f : {"ae_loss.png", "recon_train.png", "recon_val.png", "ae_best.ckpt", "ae_latest.ckpt"})
    EXPECT_TRUE(std::filesystem::exists(s.dir / f)) << f;

  // Interrupted at 100 (a checkpoint), resumed to 150: the same parameters as 150 straight.
  AeRun r("resume");
  r.dataset = s.dataset;
  ae::collect(r.dataset, r.sim, r.dir, 3);
  r.ae.train.iterations = 100;
  ae::train_autoencoder(r.ae, r.data_dir(), r.dir, 11);
  r.ae.train.iterations = 150;
  EXPECT_TRUE(ae::train_autoencoder(r.ae, r.data_dir(), r.dir, 11).resumed);
  AeRun straight("straight");
  straight.dataset = s.dataset;
  ae::collect(straight.dataset, straight.sim, straight.dir, 3);
  straight.ae.train.iterations = 150;
  ae::train_autoencoder(straight.ae, straight.data_dir(), straight.dir, 11);
  const auto a = nn::Checkpoint::load(ae::latest_checkpoint(r.dir));
  const auto b = nn::Checkpoint::load(ae::latest_checkpoint(straight.dir));
  EXPECT_TRUE(a.get("adam.m").bytes == b.get("adam.m").bytes);
  EXPECT_TRUE(a.get("ae.fc1.weight").bytes == b.get("ae.fc1.weight").bytes);
  EXPECT_EQ(a.get_int("iteration"), 150);
}

TEST(TrainAe, BadInputsGiveClearErrors) {
  AeRun s("bad");
  // No dataset yet.
  EXPECT_NE(error_of([&] { ae::train_autoencoder(s.ae, s.data_dir(), s.dir, 1); }).find("dataset not found"),
            std::string::npos);
  ae::collect(s.dataset, s.sim, s.dir, 1);
  // A damaged frame file.
  const auto train_file = ae::split_file(s.data_dir(), "train");
  std::string bytes = read_file(train_file);
  bytes[bytes.size() / 2] ^= 0x5a;
  write_file_atomic(train_file, bytes);
  EXPECT_NE(error_of([&] { ae::FrameDataset::load(train_file); }).find("checksum"), std::string::npos);
  // A truncated one.
  write_file_atomic(train_file, bytes.substr(0, bytes.size() / 3));
  EXPECT_NE(error_of([&] { ae::FrameDataset::load(train_file); }), "");
  // A checkpoint from another architecture.
  ae::Autoencoder<float> other_model(s.ae.model, 1);
  nn::Checkpoint c;
  ae::put_model(c, other_model, ae::Normalizer());
  ae::ModelConfig changed = s.ae.model;
  changed.latent = 24;
  ae::Autoencoder<float> model(changed, 1);
  const std::string e = error_of([&] { ae::get_model(c, "old.ckpt", model); });
  EXPECT_NE(e.find("old.ckpt: made for a different autoencoder architecture"), std::string::npos) << e;
  EXPECT_NE(e.find("latent"), std::string::npos) << e;
}

}  // namespace
}  // namespace hernav
