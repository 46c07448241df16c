// Held-out goals (task.goal_split): the split of a room's cells into training and validation
// goals by blocks, and resets that draw only from the set they are asked for.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "hernav/core/error.hpp"
#include "hernav/task/goal_split.hpp"
#include "hernav/task/nav_task.hpp"
#include "../sim/sim_test_support.hpp"

namespace hernav {
namespace {

using task::GoalCells;
using task::GoalSet;
using task::GoalSplitConfig;

sim::SimConfig living_room_config() {
  sim::SimConfig config;
  config.scenes = {config::Path{test::default_scene().string()}};
  return config;
}

TEST(GoalSplit, HoldsOutWholeBlocksOfTheShareAskedFor) {
  const sim::Env env(living_room_config());
  const auto& grid = *env.world(0).grid;
  const GoalSplitConfig config;  // 20 % of 0.72 m blocks
  const GoalCells cells = task::split_goal_cells(grid, config);
  ASSERT_EQ(int(cells.all.size()), grid.cell_count());
  EXPECT_EQ(cells.train.size() + cells.validation.size(), cells.all.size());
  std::set<int> train(cells.train.begin(), cells.train.end()), validation(cells.validation.begin(), cells.validation.end());
  for (const int c : cells.validation) EXPECT_FALSE(train.count(c)) << c;
  // Block by block (4 x 4 cells at 0.18 m): all of a block's cells on one side.
  std::map<std::pair<int, int>, std::set<bool>> sides;
  const auto block = [](int v) { return v >= 0 ? v / 4 : -((-v + 3) / 4); };
  for (int c = 0; c < grid.cell_count(); ++c) {
    const auto g = grid.grid_coordinates(c);
    sides[{block(g.x()), block(g.y())}].insert(validation.count(c) > 0);
    EXPECT_EQ(cells.is_validation[std::size_t(c)] != 0, validation.count(c) > 0);
  }
  int held = 0;
  for (const auto& [key, side] : sides) {
    EXPECT_EQ(side.size(), 1u) << "block " << key.first << "," << key.second << " is split";
    held += side.count(true);
  }
  EXPECT_EQ(held, int(std::lround(0.2 * double(sides.size())))) << sides.size() << " blocks";
  EXPECT_EQ(cells.blocks, int(sides.size()));
  EXPECT_EQ(cells.held_out_blocks, held);
  // The same split every time; another seed holds out other blocks; no share, no split.
  EXPECT_EQ(task::split_goal_cells(grid, config).validation, cells.validation);
  GoalSplitConfig other = config;
  other.seed = 2;
  EXPECT_NE(task::split_goal_cells(grid, other).validation, cells.validation);
  GoalSplitConfig none = config;
  none.validation = 0;
  EXPECT_TRUE(task::split_goal_cells(grid, none).validation.empty());
  EXPECT_EQ(task::split_goal_cells(grid, none).train.size(), cells.all.size());
}

TEST(GoalSplit, AGuardBandKeepsEveryHeldOutGoalBeyondReachOfATrainingGoal) {
  const sim::Env env(living_room_config());
  const auto& grid = *env.world(0).grid;
  GoalSplitConfig config;
  const double reach = task::TaskConfig{}.success_distance + grid.grid_size();  // 0.54 m
  // Without the band most held-out goals lie within reach of a training goal (the issue's
  // "interpolation over two cells"); with it none does, and only training cells were dropped.
  const auto nearest_training = [&](const GoalCells& cells, int v) {
    double best = INFINITY;
    for (const int t : cells.train) best = std::min(best, (grid.position(t) - grid.position(v)).norm());
    return best;
  };
  const GoalCells open = task::split_goal_cells(grid, config);
  int within = 0;
  for (const int v : open.validation) within += nearest_training(open, v) <= reach + 1e-9;
  EXPECT_GT(within, int(open.validation.size()) / 2);
  config.guard_m = reach;
  const GoalCells guarded = task::split_goal_cells(grid, config);
  EXPECT_EQ(guarded.validation, open.validation);
  for (const int v : guarded.validation) EXPECT_GT(nearest_training(guarded, v), reach) << v;
  EXPECT_GT(guarded.guarded, 0);
  EXPECT_EQ(guarded.train.size() + guarded.validation.size() + std::size_t(guarded.guarded), guarded.all.size());
  std::set<int> open_train(open.train.begin(), open.train.end());
  for (const int t : guarded.train) EXPECT_TRUE(open_train.count(t)) << t;
}

TEST(GoalSplit, ResetsDrawGoalsOnlyFromTheirSet) {
  const task::NavTask episodes(living_room_config(), task::TaskConfig{});
  const GoalCells& cells = episodes.goal_cells(0);
  ASSERT_FALSE(cells.validation.empty());
  Rng rng(4);
  std::set<int> seen_validation, seen_any_validation;
  for (int k = 0; k < 3000; ++k) {
    EXPECT_FALSE(cells.is_validation[std::size_t(episodes.draw(rng, GoalSet::train).goal_cell)]) << "a training draw";
    const int v = episodes.draw(rng, GoalSet::validation).goal_cell;
    EXPECT_TRUE(cells.is_validation[std::size_t(v)]);
    seen_validation.insert(v);
    const int a = episodes.draw(rng, GoalSet::any).goal_cell;
    if (cells.is_validation[std::size_t(a)]) seen_any_validation.insert(a);
  }
  EXPECT_GT(seen_validation.size(), cells.validation.size() / 2) << "validation goals spread over the held-out blocks";
  EXPECT_FALSE(seen_any_validation.empty()) << "any: every goal, held-out ones included";
}

TEST(GoalSplit, AskingForValidationGoalsWithoutASplitIsAClearError) {
  task::TaskConfig rules;
  rules.goal_split.validation = 0;
  task::NavTask episodes(test::small_room_config(), rules);
  Rng rng(5);
  EXPECT_NO_THROW(episodes.reset(rng));
  try {
    episodes.reset(rng, GoalSet::validation);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no validation goal cell"), std::string::npos) << e.what();
  }
}

TEST(NavGrid, CellNearFindsTheCellOfAPosition) {
  const sim::Env env(test::small_room_config());
  const auto& grid = *env.world(0).grid;
  for (int c = 0; c < grid.cell_count(); ++c) {
    EXPECT_EQ(grid.cell_near(grid.position(c)), c);
    EXPECT_EQ(grid.cell_near(grid.position(c) + Eigen::Vector2d(0.08, -0.08)), c);
  }
  EXPECT_EQ(grid.cell_near(Eigen::Vector2d(100.0, 100.0)), -1);
  EXPECT_EQ(grid.cell_near(Eigen::Vector2d(NAN, 0.0)), -1);
}

}  // namespace
}  // namespace hernav
