// A tiny complete agent set-up for the learning tests: the 2.4 m test room at 32x32 pixels, an
// autoencoder checkpoint (randomly initialised: a random convolutional projection of the frame,
// which is enough for this room), and a small recurrent Q-network.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/evaluate_run.hpp"
#include "hernav/rl/rl_config.hpp"
#include "hernav/rl/trainer.hpp"
#include "hernav/sim/sim_config.hpp"
#include "hernav/task/task_config.hpp"
#include "../support/test_precision.hpp"

namespace hernav::test {

struct TinyAgentSetup {
  std::filesystem::path run_dir;
  sim::SimConfig sim;
  task::TaskConfig task;
  ae::ModelConfig ae_model;
  rl::RlConfig rl;
  nn::Precision precision = test::precision();  // the Q-networks' (test_precision.hpp)

  explicit TinyAgentSetup(const std::string& name) {
    run_dir = std::filesystem::temp_directory_path() / ("hernav_rl_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(run_dir);
    std::filesystem::create_directories(run_dir);
    sim.scenes = {config::Path{(std::filesystem::path(HERNAV_TEST_DATA) / "small_room" / "scene.yaml").string()}};

    sim.camera.width = sim.camera.height = 32;
    task.max_steps = 60;
    // The hernav variant: a blocked move fails and costs -2 (the thesis's terminal -1 makes
    // crashing pay under the sparse reward; evaluation still fails an episode at a collision).
    task.collision_ends_episode = false;
    // Every goal may be trained on: held out, two of the small room's nine blocks would be a
    // fifth of its floor. Learning.HeldOutGoalsAreReachedToo trains with the split.
    task.goal_split.validation = 0;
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
    c.save(RunFiles(run_dir).ae_best());
    rl.network.lstm_units = 64;
    rl.network.fc_units = 64;
    rl.replay.capacity = 50000;
    rl.epsilon.n = 40;
    task.reward.collision = -2.0;
    rl.train.updates_per_episode = 16;
    rl.train.warmup_transitions = 300;
    rl.train.eval_every = 1000000;
    rl.train.eval_episodes = 50;
    rl.train.checkpoint_every = 1000000;
    rl.eval.episodes = 100;
  }
  ~TinyAgentSetup() { std::filesystem::remove_all(run_dir); }
};

// Training and evaluation of a set-up, in its precision.
inline rl::AgentTrainSummary train_agent(const TinyAgentSetup& s, std::uint64_t seed, int stop_after = 0) {
  return rl::train_agent(s.sim, s.task, s.rl, s.run_dir, seed, stop_after, s.precision);
}
inline rl::EvalResult evaluate(const TinyAgentSetup& s, rl::EvalRequest request) {
  request.precision = s.precision;
  return rl::evaluate_run(s.sim, s.task, s.rl, s.run_dir, request);
}

// Expects `a` and `b` to hold the same entries (no name in one only) with the same bytes (two
// runs that must be bit-identical); returns how many entries were compared, which is all of a's
// when nothing is missing. `where` is added to each failure (e.g. the MPI rank). The run ids
// (lineage.*, core/run_id.hpp) are each run's own, so two runs differ there by design.
inline int expect_identical_checkpoints(const nn::Checkpoint& a, const nn::Checkpoint& b, const std::string& where = "") {
  int compared = 0;
  for (const auto& entry : a.entries()) {
    if (entry.name.starts_with("lineage.")) continue;
    if (!b.has(entry.name)) {
      ADD_FAILURE() << entry.name << " is missing from the second checkpoint" << where;
      continue;
    }
    EXPECT_TRUE(entry.bytes == b.get(entry.name).bytes) << entry.name << where;
    ++compared;
  }
  for (const auto& entry : b.entries())
    if (!a.has(entry.name)) ADD_FAILURE() << entry.name << " is only in the second checkpoint" << where;
  return compared;
}

// Entries every agent checkpoint holds (rl/agent_checkpoint.cpp, rl/trainer.cpp), one or more
// of each part of the state a resumed run restores: networks, target, Adam, counters, ε, the
// random stream, the replay, the training log and the latent transform.
inline const std::vector<std::string>& agent_state_entries() {
  static const std::vector<std::string> names = {
      "agent.network",         "episode",          "online.lstm.weight_ih", "online.lstm.weight_hh",
      "online.lstm.bias",      "online.fc.weight", "online.out.weight",     "target.lstm.weight_ih",
      "target.out.weight",     "adam.m",           "adam.v",                "adam.t",
      "learner.updates",       "epsilon",          "rng",                   "replay.episodes",
      "replay.goals",          "replay.steps",     "replay.positions",      "log.episode",
      "log.steps",             "log.loss",         "latents.mean",          "train.envs"};
  return names;
}

// Two agent checkpoints that must be bit-identical: expect_identical_checkpoints, and every
// entry of agent_state_entries() among those compared, so the comparison cannot pass on a
// checkpoint that lacks part of the agent's state (or on two empty ones). Returns the count.
inline int expect_identical_agent_checkpoints(const nn::Checkpoint& a, const nn::Checkpoint& b,
                                              const std::string& where = "") {
  for (const auto& name : agent_state_entries()) EXPECT_TRUE(a.has(name)) << name << " is not in the checkpoint" << where;
  const int compared = expect_identical_checkpoints(a, b, where);
  const auto lineage = std::count_if(a.entries().begin(), a.entries().end(),
                                     [](const auto& entry) { return entry.name.starts_with("lineage."); });
  EXPECT_EQ(static_cast<std::size_t>(compared + lineage), a.entries().size()) << where;
  EXPECT_GE(static_cast<std::size_t>(compared), agent_state_entries().size()) << where;
  return compared;
}

}  // namespace hernav::test
