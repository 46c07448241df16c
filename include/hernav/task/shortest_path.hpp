// The shortest way to a goal on the grid: SPL's yardstick and an episode's shortest path.
#pragma once
#include <Eigen/Core>

#include <functional>
#include <vector>

#include "hernav/sim/nav_grid.hpp"
#include "hernav/task/rules.hpp"

namespace hernav::task {

// The cells of a shortest collision-free way from `start_cell` to the nearest cell where
// `arrived(cell)` holds, the start first (breadth-first over the grid's moves; turns cost no
// distance). Empty when no such cell can be reached.
std::vector<int> shortest_path(const sim::NavGrid& grid, int start_cell, const std::function<bool(int)>& arrived);

// Metres along a path of cells (NaN for an empty one).
double path_length_m(const sim::NavGrid& grid, const std::vector<int>& path);

// Metres of the shortest way from `start_cell` of room `scene` to any cell the rules count as
// reaching `goal`: the episode's shortest path under the thesis's oracle stop. NaN when none.
double shortest_path_m(const sim::NavGrid& grid, int scene, int start_cell, const Eigen::Vector2d& goal,
                       const TaskRules& rules);

// Metres of the shortest way from `start_cell` to `goal_cell` itself: the geodesic distance of
// Habitat's episodes and SPL (to the goal point). NaN when the goal cannot be reached.
double geodesic_distance_m(const sim::NavGrid& grid, int start_cell, int goal_cell);

}  // namespace hernav::task
