// rl.replay.stored_state (R2D2): the replay keeps, before each step of a lived episode, the LSTM
// state that step's observation was fed into: zeros at the first step, then the state after the
// episode's observations so far. Recomputed here step by step through the network that acted,
// for one env and for four (the batched path, which once recorded the state after o_t).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hernav/ae/encoder.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/agent_checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/replay.hpp"
#include "hernav/rl/trainer.hpp"
#include "rl_test_support.hpp"

namespace hernav {
namespace {

class StoredState : public testing::TestWithParam<int> {};

TEST_P(StoredState, IsTheStateEachStepStartedFrom) {
  const int envs = GetParam();
  test::TinyAgentSetup s("stored_state_" + std::to_string(envs));
  s.rl.train.episodes = 8;
  s.rl.train.envs = envs;
  s.rl.train.updates_per_episode = 0;  // the network that acted is the one the checkpoint holds
  s.rl.replay.stored_state = true;
  test::train_agent(s, 3);

  const nn::Checkpoint checkpoint = nn::Checkpoint::load(RunFiles(s.run_dir).agent_latest());
  sim::Env env(s.sim);
  const rl::NetworkConfig network = rl::network_for(s.rl, s.ae_model.latent, env.action_count());
  rl::DrqnNetwork online(network, 1);
  rl::LatentTransform latent_transform;
  rl::load_agent_network(checkpoint, "agent checkpoint", online, latent_transform);
  online.set_precision(s.precision);
  ae::FrozenEncoder encoder(rl::encoder_checkpoint(s.rl, s.run_dir));
  const task::LatentTable latents = rl::encode_scenes(env, encoder, latent_transform);
  const task::ObservationLayout layout = rl::layout_for(network, s.sim.grid_size, s.task.success_distance);
  rl::SequenceReplay replay(s.rl.replay, s.rl.her, task::TaskRules(s.task));
  replay.load(checkpoint, "replay.");
  ASSERT_EQ(replay.episode_count(), 8u);

  const int hidden = network.lstm_units;
  nn::Tensor<float> x({1, 1, layout.size()}), h({1, hidden}), c({1, hidden});
  int compared = 0;
  for (std::size_t e = 0; e < replay.episode_count(); ++e) {
    const rl::Episode& episode = replay.episode(static_cast<int>(e));
    ASSERT_EQ(episode.h.size(), episode.steps.size() * static_cast<std::size_t>(hidden)) << e;
    h.zero();
    c.zero();
    for (int t = 0; t < episode.length(); ++t) {
      const float* stored_h = episode.h.data() + static_cast<std::size_t>(t) * hidden;
      const float* stored_c = episode.c.data() + static_cast<std::size_t>(t) * hidden;
      double worst = 0, norm = 0;
      for (int k = 0; k < hidden; ++k) {
        worst = std::max({worst, std::abs(double(stored_h[k]) - h.data()[k]), std::abs(double(stored_c[k]) - c.data()[k])});
        norm += std::abs(double(stored_h[k]));
      }
      // A batch of four sums in another order than a batch of one: float rounding only.
      EXPECT_LT(worst, 1e-5) << "episode " << e << ", step " << t;
      if (t == 0) {
        EXPECT_EQ(norm, 0.0) << "episode " << e << ": the first step starts from zeros";
      } else {
        EXPECT_GT(norm, 0.0) << "episode " << e << ", step " << t;
      }
      const rl::EpisodeStep& step = episode.steps[static_cast<std::size_t>(t)];
      task::write_observation(layout, latents.code(episode.scene, step.pose), step.position,
                              sim::NavGrid::pose_heading(step.pose), episode.goal,
                              episode.previous_action(t), x.data());
      online.forward(x, &h, &c);
      std::copy_n(online.lstm().final_h().data(), h.size(), h.data());
      std::copy_n(online.lstm().final_c().data(), c.size(), c.data());
      ++compared;
    }
  }
  EXPECT_GT(compared, 8);
}

INSTANTIATE_TEST_SUITE_P(Envs, StoredState, testing::Values(1, 4));

}  // namespace
}  // namespace hernav
