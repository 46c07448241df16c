// Learning tests: small runs that must actually learn. The thesis's sparse agents failed (6-8 %);
// here sparse reward with HER must reach 80 % where the same run without HER stays far below, and
// an agent that sees only images (no position) must still reach 60 %.
#include <gtest/gtest.h>

#include "hernav/rl/evaluate_run.hpp"
#include "hernav/rl/trainer.hpp"
#include "../rl/rl_test_support.hpp"

namespace hernav {
namespace {

// Greedy success over 500 episodes: a 95 % interval of about ±3 points at 85 %, where 100 gave ±7
// and the same agent scored 0.93 on one set of 100 and 0.86 on another.
double greedy_success(test::TinyAgentSetup& s) {
  test::train_agent(s, 5);
  rl::EvalRequest request;
  request.episodes = 500;
  return test::evaluate(s, request).metrics.success_rate;
}

// The sparse-reward task of these tests: short episodes (20 steps), where random walks rarely
// reach the goal, so only HER's relabelled successes teach much; 300 episodes.
void use_sparse_task(test::TinyAgentSetup& s, bool her) {
  s.task.max_steps = 20;
  s.rl.train.updates_per_episode = 16;
  s.task.reward.kind = task::RewardKind::sparse;
  s.rl.her = {her, rl::HerStrategy::future, 4};
  s.rl.train.episodes = 300;
}

TEST(Learning, SparseRewardLearnsWithHerAndNotWithout) {
  test::TinyAgentSetup with_her("her");
  use_sparse_task(with_her, true);
  const double her = greedy_success(with_her);

  test::TinyAgentSetup without("noher");
  use_sparse_task(without, false);
  const double plain = greedy_success(without);
  std::printf("sparse reward: greedy success %.2f with HER, %.2f without\n", her, plain);
  EXPECT_GE(her, 0.80);
  // Far below: 0.87 vs 0.62 over 500 episodes (deterministic runs); the difference of two rates
  // near 0.75 over 500 episodes each has a standard error of about 0.03, so 0.15 is 5 of them.
  EXPECT_LE(plain, her - 0.15);
}

TEST(Learning, TwoParallelEnvsLearnWithHer) {
  // rl.train.envs: 2 makes half the updates, each on twice the sequences: twice the episodes
  // give the single-env test's update count (docs/scaling.md).
  test::TinyAgentSetup s("envs2");
  use_sparse_task(s, true);
  s.rl.train.envs = 2;
  s.rl.train.episodes = 600;
  const double success = greedy_success(s);
  std::printf("sparse reward, 2 envs: greedy success %.2f\n", success);
  EXPECT_GE(success, 0.80);
}

TEST(Learning, TwoParallelEnvsWithAFixedUpdateBatchLearn) {
  // update_batch: fixed keeps batch_size sequences per update, so 600 episodes in rounds of 2
  // make as many updates of the same batch size as the single-env test's 300, each episode
  // replayed half as much: the setting that buys episodes/s (docs/scaling.md) must still learn.
  test::TinyAgentSetup s("envs2_fixed");
  use_sparse_task(s, true);
  s.rl.train.envs = 2;
  s.rl.train.update_batch = rl::UpdateBatch::fixed;
  s.rl.train.episodes = 600;
  const double success = greedy_success(s);
  std::printf("sparse reward, 2 envs, fixed update batch: greedy success %.2f\n", success);
  EXPECT_GE(success, 0.80);
}

TEST(Learning, ImagesOnlyAgentFindsItsWay) {
  test::TinyAgentSetup s("images");
  s.rl.inputs = rl::AgentInputs::images_only;
  s.task.reward.kind = task::RewardKind::shaped;
  s.rl.train.episodes = 300;
  const double success = greedy_success(s);
  std::printf("images only: greedy success %.2f\n", success);
  EXPECT_GE(success, 0.60);
}

// With held-out goals (the default task.goal_split), the agent trains on the other blocks' goals
// only, HER included, and must still reach the held-out ones: the small room's validation goals.
TEST(Learning, HeldOutGoalsAreReachedToo) {
  test::TinyAgentSetup s("heldout");
  s.task.goal_split = task::GoalSplitConfig{};
  s.task.reward.kind = task::RewardKind::shaped;
  s.rl.her = {true, rl::HerStrategy::future, 4};
  s.rl.train.episodes = 300;
  test::train_agent(s, 5);
  rl::EvalRequest request;
  request.episodes = 500;
  request.goals = task::GoalSet::train;
  const double train = test::evaluate(s, request).metrics.success_rate;
  request.goals = task::GoalSet::validation;
  const double validation = test::evaluate(s, request).metrics.success_rate;
  std::printf("held-out goals: greedy success %.2f on training goals, %.2f on validation goals\n", train, validation);
  // 0.97 on both here (deterministic runs); 500 episodes at 0.9 give an interval of about ±3 points.
  EXPECT_GE(train, 0.85);
  EXPECT_GE(validation, 0.85);
}

}  // namespace
}  // namespace hernav
