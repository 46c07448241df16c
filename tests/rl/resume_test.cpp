// A training run interrupted and resumed from its checkpoint makes exactly the updates an
// uninterrupted run makes: same networks, optimiser, replay, ε and random streams.
#include <gtest/gtest.h>

#include "hernav/core/run_files.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/trainer.hpp"
#include "rl_test_support.hpp"

namespace hernav {
namespace {

TEST(AgentResume, ContinuesWithTheSameNextUpdates) {
  test::TinyAgentSetup straight("straight"), resumed("resumed");
  for (auto* s : {&straight, &resumed}) {
    s->rl.train.episodes = 8;
    s->rl.train.warmup_transitions = 50;
    s->rl.train.updates_per_episode = 4;
    s->rl.her.strategy = rl::HerStrategy::future;
  }
  test::train_agent(straight, 9);
  const auto first = test::train_agent(resumed, 9, /*stop_after=*/5);
  EXPECT_EQ(first.episodes, 5);
  const auto second = test::train_agent(resumed, 9);
  EXPECT_EQ(second.start_episode, 5);
  EXPECT_EQ(second.episodes, 8);
  EXPECT_GT(second.updates, 0);  // the resumed call made updates of its own, which are compared below

  const auto a = nn::Checkpoint::load(RunFiles(straight.run_dir).agent_latest());
  const auto b = nn::Checkpoint::load(RunFiles(resumed.run_dir).agent_latest());
  EXPECT_EQ(a.get_int("episode"), 8);
  EXPECT_EQ(b.get_int("episode"), 8);
  // The parts a resume must restore, each named so a failure says which; a missing one fails.
  for (const char* name : {"online.lstm.weight_ih", "target.out.weight", "adam.m", "replay.steps", "log.loss"}) {
    ASSERT_TRUE(a.has(name)) << name << " is not in the uninterrupted run's checkpoint";
    ASSERT_TRUE(b.has(name)) << name << " is not in the resumed run's checkpoint";
    EXPECT_TRUE(a.get(name).bytes == b.get(name).bytes) << name;
  }
  EXPECT_EQ(a.get_text("rng"), b.get_text("rng"));
  test::expect_identical_agent_checkpoints(a, b);
}

}  // namespace
}  // namespace hernav
