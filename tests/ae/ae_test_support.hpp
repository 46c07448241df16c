// A tiny collect + train-ae set-up on the test room (32x32 frames, a small autoencoder).
#pragma once
#include <filesystem>

#include "hernav/ae/ae_config.hpp"
#include "hernav/ae/collect.hpp"
#include "hernav/ae/dataset_config.hpp"
#include "hernav/sim/sim_config.hpp"
#include "hernav/task/task_config.hpp"

namespace hernav::test {

struct AeRun {
  std::filesystem::path dir;
  sim::SimConfig sim;
  task::TaskConfig task;  // when a random walk's episode ends (collect)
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
    dataset.test_scenes = {config::Path{(std::filesystem::path(HERNAV_SOURCE_DIR) / "scenes/bathroom/scene.yaml").string()}};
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

}  // namespace hernav::test
