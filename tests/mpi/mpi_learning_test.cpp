// Two ranks learn the small room (the learning tests' sparse-reward set-up with HER), and the
// greedy evaluation split across the ranks equals an unsplit evaluation of the same network.
#include <gtest/gtest.h>

#include <cstdio>

#include "hernav/core/mpi.hpp"
#include "hernav/rl/evaluate_run.hpp"
#include "hernav/rl/trainer.hpp"
#include "../rl/rl_test_support.hpp"

namespace hernav {
namespace {

TEST(MpiLearning, TwoRanksLearnTheSmallRoom) {
  test::TinyAgentSetup s("mpi_learn");
  s.task.max_steps = 20;
  s.task.reward.kind = task::RewardKind::sparse;
  s.rl.her = {true, rl::HerStrategy::future, 4};
  s.rl.train.episodes = 600;  // over both ranks: 300 each, the single-process test's updates
  s.rl.train.updates_per_episode = 16;
  s.rl.train.eval_episodes = s.rl.eval.episodes = 100;
  const auto summary = test::train_agent(s, 5);
  if (mpi::rank() == 0) {
    rl::EvalRequest request;
    const double unsplit = test::evaluate(s, request).metrics.success_rate;
    std::printf("2 ranks: greedy success %.2f (split evaluation %.2f)\n", unsplit, summary.last_eval.success_rate);
    EXPECT_EQ(summary.last_eval.success_rate, unsplit);
    EXPECT_GE(unsplit, 0.80);
  }
}

}  // namespace
}  // namespace hernav
