// Shaping along the floor: the fields agree with a breadth-first search from the start, and a
// step round an obstacle that the straight line calls "farther" is "closer" along the floor.
#include <gtest/gtest.h>

#include <cmath>

#include "hernav/task/geodesic_field.hpp"
#include "hernav/task/nav_task.hpp"
#include "hernav/task/shortest_path.hpp"
#include "../sim/sim_test_support.hpp"

namespace hernav {
namespace {

TEST(GeodesicFields, AgreeWithASearchFromEachStart) {
  const task::NavTask task(test::small_room_config(), task::TaskConfig{});
  const task::GeodesicFields fields(task.sim().worlds());
  const sim::NavGrid& grid = *task.sim().world(0).grid;
  for (int start = 0; start < grid.cell_count(); start += 7)
    for (int goal = 0; goal < grid.cell_count(); goal += 5)
      EXPECT_DOUBLE_EQ(fields.distance(0, grid.position(start), grid.position(goal)),
                       task::geodesic_distance_m(grid, start, goal))
          << start << " -> " << goal;
  EXPECT_TRUE(std::isnan(fields.distance(0, {50.0, 50.0}, grid.position(0))));
}

TEST(GeodesicFields, ShapingRewardsTheWayRoundAnObstacle) {
  // Find a move that takes the agent farther from the goal in a straight line but nearer along
  // the floor (the way round the small room's crate): the thesis's shaping scores it as farther
  // (-1 + the metres lost), geodesic shaping as closer (-0.1).
  task::TaskConfig euclidean, geodesic;
  geodesic.reward.distance = task::ShapingDistance::geodesic;
  const task::NavTask line(test::small_room_config(), euclidean), floor(test::small_room_config(), geodesic);
  const sim::NavGrid& grid = *floor.sim().world(0).grid;
  const task::GeodesicFields fields(floor.sim().worlds());
  int found = 0;
  for (int goal = 0; goal < grid.cell_count() && found == 0; ++goal)
    for (int c = 0; c < grid.cell_count() && found == 0; ++c)
      for (int d = 0; d < sim::kHeadings; ++d) {
        const int n = grid.neighbour(c, d);
        if (n < 0) continue;
        const Eigen::Vector2d from = grid.position(c), to = grid.position(n), g = grid.position(goal);
        if (floor.rules().reached(floor.rules().distance(0, to, g))) continue;
        const bool farther_line = (to - g).norm() > (from - g).norm() + 1e-9;
        const bool nearer_floor = fields.distance(0, to, g) < fields.distance(0, from, g) - 1e-9;
        if (!farther_line || !nearer_floor) continue;
        EXPECT_DOUBLE_EQ(line.rules().reward(0, from, to, g, false), -1.0 + ((to - g).norm() - (from - g).norm()));
        EXPECT_DOUBLE_EQ(floor.rules().reward(0, from, to, g, false), -0.1);
        // Success is the straight line's under both: a step into the radius scores 0.
        ++found;
        break;
      }
  EXPECT_EQ(found, 1) << "the small room's crate makes such a detour";
}

}  // namespace
}  // namespace hernav
