// The shortest way to a goal on the grid: SPL's yardstick and an episode's shortest path.
#pragma once
#include <Eigen/Core>

#include "hernav/sim/nav_grid.hpp"
#include "hernav/task/rules.hpp"

namespace hernav::task {

// Metres of the shortest collision-free way from `start_cell` of room `scene` to any cell the
// rules count as reaching `goal` (breadth-first over the grid's moves; turns cost no distance).
// NaN when no such cell can be reached.
double shortest_path_m(const sim::NavGrid& grid, int scene, int start_cell, const Eigen::Vector2d& goal,
                       const TaskRules& rules);

}  // namespace hernav::task
