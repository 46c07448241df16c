// A tiny complete agent set-up for the learning tests: the 2.4 m test room at 32x32 pixels, an
// autoencoder checkpoint (randomly initialised: a random convolutional projection of the frame,
// which is enough for this room), and a small recurrent Q-network.
#pragma once
#include <filesystem>

#include "hernav/ae/ae_checkpoint.hpp"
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

}  // namespace hernav::test
