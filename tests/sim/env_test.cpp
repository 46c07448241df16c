// The task: resets, success within the distance, collisions under both rules, time-outs.
#include <gtest/gtest.h>

#include "hernav/core/error.hpp"
#include "hernav/sim/env.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

using sim::Action;
using sim::NavGrid;

TEST(Env, ResetDrawsAGoalFartherThanTheSuccessDistance) {
  sim::Env env(test::small_room_config());
  Rng rng(3);
  for (int k = 0; k < 200; ++k) {
    const auto o = env.reset(rng);
    EXPECT_GT(o.distance, 0.36 + 1e-6);
    EXPECT_NEAR(o.distance, (o.position - o.goal).norm(), 1e-12);
  }
}

TEST(Env, ReachingTwoCellsFromTheGoalSucceeds) {
  sim::Env env(test::small_room_config());
  const auto& grid = *env.world(0).grid;
  const int start = grid.start_cell();  // (-0.72, -0.72)
  // Goal three cells along +z; two moves ahead leave exactly 0.18 m... one move leaves 0.36 m.
  const int goal = grid.cell_at(0, 3);
  ASSERT_GE(goal, 0);
  env.reset_to(0, NavGrid::pose_index(start, 0), goal);
  const auto r = env.step(Action::MoveAhead);
  EXPECT_NEAR(r.observation.distance, 0.36, 1e-9);
  EXPECT_NEAR(r.previous_distance, 0.54, 1e-9);
  EXPECT_TRUE(r.reached);
  EXPECT_TRUE(r.done);
  EXPECT_FALSE(r.timed_out);
  EXPECT_THROW(env.step(Action::MoveAhead), Error);
}

TEST(Env, CollisionEndsTheEpisodeUnderTheThesisRule) {
  sim::Env env(test::small_room_config());
  const auto& grid = *env.world(0).grid;
  const int wall_cell = grid.cell_at(-1, 0);  // x = -0.90, next to the west wall
  ASSERT_GE(wall_cell, 0);
  env.reset_to(0, NavGrid::pose_index(wall_cell, 1), grid.cell_at(3, 3));
  const auto r = env.step(Action::MoveAhead);
  EXPECT_TRUE(r.collided);
  EXPECT_FALSE(r.moved);
  EXPECT_TRUE(r.done);
  EXPECT_FALSE(r.reached);
}

TEST(Env, CollisionOnlyFailsTheMoveUnderAi2ThorRules) {
  auto config = test::small_room_config();
  config.collision_ends_episode = false;
  sim::Env env(config);
  const auto& grid = *env.world(0).grid;
  const int wall_cell = grid.cell_at(-1, 0);
  env.reset_to(0, NavGrid::pose_index(wall_cell, 1), grid.cell_at(3, 3));
  const auto r = env.step(Action::MoveAhead);
  EXPECT_TRUE(r.collided);
  EXPECT_FALSE(r.done);
  EXPECT_EQ(r.observation.cell, wall_cell);
  EXPECT_FALSE(env.step(Action::RotateLeft).over());
}

TEST(Env, TimeOutIsNotATrueEnd) {
  auto config = test::small_room_config();
  config.max_steps = 5;
  sim::Env env(config);
  const auto& grid = *env.world(0).grid;
  env.reset_to(0, NavGrid::pose_index(grid.start_cell(), 0), grid.cell_at(4, 4));
  sim::StepResult r;
  for (int k = 0; k < 5; ++k) r = env.step(Action::RotateLeft);
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.done);
  EXPECT_EQ(r.steps, 5);
}

TEST(Env, CoreActionSetRejectsExtendedActions) {
  sim::Env env(test::small_room_config());
  Rng rng(1);
  env.reset(rng);
  EXPECT_EQ(env.action_count(), 3);
  EXPECT_THROW(env.step(Action::MoveLeft), Error);
}

TEST(Env, SameSeedGivesTheSameEpisodes) {
  sim::Env a(test::small_room_config()), b(test::small_room_config());
  Rng ra(11), rb(11);
  for (int k = 0; k < 20; ++k) {
    const auto oa = a.reset(ra), ob = b.reset(rb);
    EXPECT_EQ(oa.pose, ob.pose);
    EXPECT_EQ(oa.goal_cell, ob.goal_cell);
  }
}

}  // namespace
}  // namespace hernav
