// A tiny complete agent set-up for the learning tests: the 2.4 m test room at 32x32 pixels, an
// autoencoder checkpoint (randomly initialised: a random convolutional projection of the frame,
// which is enough for this room), and a small recurrent Q-network.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/rl_config.hpp"
#include "hernav/sim/sim_config.hpp"

namespace hernav::test {

struct TinyAgentSetup {
  std::filesystem::path run_dir;
  sim::SimConfig sim;
  ae::ModelConfig ae_model;
  rl::RlConfig rl;

  explicit TinyAgentSetup(const std::string& name) {
    run_dir = std::filesystem::temp_directory_path() / ("hernav_rl_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(run_dir);
    std::filesystem::create_directories(run_dir);
    sim.scenes = {config::Path{(std::filesystem::path(HERNAV_TEST_DATA) / "small_room" / "scene.yaml").string()}};
    sim.camera.width = sim.camera.height = 32;
    sim.max_steps = 60;
    // The hernav variant: a blocked move fails and costs -2 (the thesis's terminal -1 makes
    // crashing pay under the sparse reward; evaluation still fails an episode at a collision).
    sim.collision_ends_episode = false;
    ae_model.resolution = 32;
    ae_model.latent = 32;
    ae_model.bottleneck_channels = 4;
    ae_model.encoder_widths = {4, 8, 8, 8, 8, 8};
    ae_model.encoder_strides = {2, 2, 2, 2, 1, 1};
    ae_model.decoder_widths = {8, 8, 8, 8, 4, 3};
    ae_model.decoder_strides = {2, 2, 2, 2, 1, 1};
    ae::Autoencoder<float> model(ae_model, 3);
    nn::Checkpoint c;
    ae::put_model(c, model, ae::Normalizer());
    c.save(run_dir / "ae_best.ckpt");
    rl.network.lstm_units = 64;
    rl.network.fc_units = 64;
    rl.replay.capacity = 50000;
    rl.epsilon.n = 40;
    rl.reward.collision = -2.0;
    rl.train.updates_per_episode = 16;
    rl.train.warmup_transitions = 300;
    rl.train.eval_every = 1000000;
    rl.train.eval_episodes = 50;
    rl.train.checkpoint_every = 1000000;
    rl.eval.episodes = 100;
  }
  ~TinyAgentSetup() { std::filesystem::remove_all(run_dir); }
};

// Expects every entry of `a` in `b` with the same bytes (two runs that must be bit-identical);
// returns how many entries were compared. `where` is added to each failure (e.g. the MPI rank).
inline int expect_identical_checkpoints(const nn::Checkpoint& a, const nn::Checkpoint& b, const std::string& where = "") {
  int compared = 0;
  for (const auto& entry : a.entries()) {
    if (!b.has(entry.name)) {
      ADD_FAILURE() << entry.name << " is missing from the second checkpoint" << where;
      continue;
    }
    EXPECT_TRUE(entry.bytes == b.get(entry.name).bytes) << entry.name << where;
    ++compared;
  }
  return compared;
}

}  // namespace hernav::test
