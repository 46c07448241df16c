// Each case of the thesis's reward equations, read in the order the issue fixes.
#include <gtest/gtest.h>

#include <cmath>

#include "hernav/task/reward.hpp"

namespace hernav::task {
namespace {

constexpr double kThreshold = 0.36;

TEST(ShapedReward, CollisionComesFirst) {
  // Even a collision next to the goal is a collision.
  EXPECT_EQ(shaped_reward(0.54, 0.2, true, kThreshold), -1.0);
  EXPECT_EQ(shaped_reward(0.54, 0.54, true, kThreshold, -50.0), -50.0);
}

TEST(ShapedReward, SuccessIsJudgedOnTheNextDistanceWithTolerance) {
  EXPECT_EQ(shaped_reward(0.54, 0.36, false, kThreshold), 0.0);
  // 0.36 built from float steps may come out a hair above 0.36.
  EXPECT_EQ(shaped_reward(0.54, 0.18f + 0.18f + 1e-8, false, kThreshold), 0.0);
  // Being within the distance before the step does not count: d_{t+1} decides.
  EXPECT_EQ(shaped_reward(0.18, 0.54, false, kThreshold), -1.0 + (0.54 - 0.18));
}

TEST(ShapedReward, CloserSameFarther) {
  EXPECT_EQ(shaped_reward(1.08, 0.90, false, kThreshold), -0.1);
  EXPECT_EQ(shaped_reward(1.08, 1.08, false, kThreshold), -0.5);
  EXPECT_EQ(shaped_reward(1.08, 1.08 + 1e-9, false, kThreshold), -0.5);  // a turn: same cell
  EXPECT_DOUBLE_EQ(shaped_reward(0.90, 1.08, false, kThreshold), -1.0 + 0.18);
}

TEST(SparseReward, ZeroWithinTheDistanceMinusOneOtherwise) {
  EXPECT_EQ(sparse_reward(0.54, 0.36, false, kThreshold), 0.0);
  EXPECT_EQ(sparse_reward(0.54, 0.37, false, kThreshold), -1.0);
  EXPECT_EQ(sparse_reward(0.90, 0.54, false, kThreshold), -1.0);
  EXPECT_EQ(sparse_reward(0.54, 0.36, true, kThreshold), -1.0);
  EXPECT_EQ(sparse_reward(0.54, 0.54, true, kThreshold, -50.0), -50.0);
}

TEST(RewardConfig, DispatchesOnKind) {
  RewardConfig config;
  config.kind = RewardKind::sparse;
  EXPECT_EQ(reward(config, 1.08, 0.90, false, kThreshold), -1.0);
  config.kind = RewardKind::shaped;
  EXPECT_EQ(reward(config, 1.08, 0.90, false, kThreshold), -0.1);
}

}  // namespace
}  // namespace hernav::task
