// The simulator's moves under AI2-THOR's semantics: a turn changes the heading, a move the cell,
// a blocked move fails and leaves the agent where it was; actions outside the set are refused.
#include <gtest/gtest.h>

#include "hernav/core/error.hpp"
#include "hernav/sim/env.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

using sim::Action;
using sim::NavGrid;

TEST(Env, TurnsChangeTheHeadingAndMovesTheCell) {
  sim::Env env(test::small_room_config());
  const auto& grid = *env.world(0).grid;
  const int start = grid.start_cell();
  env.place(0, NavGrid::pose_index(start, 0));
  const sim::Move turn = env.step(Action::RotateRight);
  EXPECT_TRUE(turn.moved);
  EXPECT_FALSE(turn.collided);
  EXPECT_EQ(env.state().heading, 1);
  EXPECT_EQ(env.state().cell, start);
  env.step(Action::RotateLeft);
  const sim::Move ahead = env.step(Action::MoveAhead);  // along +z
  EXPECT_TRUE(ahead.moved);
  EXPECT_EQ(env.state().cell, grid.cell_at(0, 1));
  EXPECT_NEAR((env.state().position - grid.position(start)).norm(), grid.grid_size(), 1e-9);
}

TEST(Env, ABlockedMoveLeavesTheAgentWhereItWas) {
  sim::Env env(test::small_room_config());
  const auto& grid = *env.world(0).grid;
  const int wall_cell = grid.cell_at(-1, 0);  // x = -0.90, next to the west wall
  ASSERT_GE(wall_cell, 0);
  env.place(0, NavGrid::pose_index(wall_cell, 1));  // facing -x
  const sim::Move m = env.step(Action::MoveAhead);
  EXPECT_TRUE(m.collided);
  EXPECT_FALSE(m.moved);
  EXPECT_EQ(env.state().pose, NavGrid::pose_index(wall_cell, 1));
}

TEST(Env, CoreActionSetRejectsExtendedActionsAndPosesOffTheGrid) {
  sim::Env env(test::small_room_config());
  env.place(0, 0);
  EXPECT_EQ(env.action_count(), 3);
  EXPECT_THROW(env.step(Action::MoveLeft), Error);
  EXPECT_THROW(env.place(0, env.world(0).grid->pose_count()), Error);
  EXPECT_THROW(env.place(1, 0), Error);
}

}  // namespace
}  // namespace hernav
