#include "hernav/task/shortest_path.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace hernav::task {

std::vector<int> shortest_path(const sim::NavGrid& grid, int start_cell, const std::function<bool(int)>& arrived) {
  std::vector<int> parent(static_cast<std::size_t>(grid.cell_count()), -2);  // -2: not reached yet
  std::deque<int> queue{start_cell};
  parent[static_cast<std::size_t>(start_cell)] = -1;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    if (arrived(c)) {
      std::vector<int> path;
      for (int at = c; at >= 0; at = parent[static_cast<std::size_t>(at)]) path.push_back(at);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (int d = 0; d < sim::kHeadings; ++d) {
      const int n = grid.neighbour(c, d);
      if (n >= 0 && parent[static_cast<std::size_t>(n)] == -2) {
        parent[static_cast<std::size_t>(n)] = c;
        queue.push_back(n);
      }
    }
  }
  return {};
}

double path_length_m(const sim::NavGrid& grid, const std::vector<int>& path) {
  return path.empty() ? NAN : double(path.size() - 1) * grid.grid_size();
}

double shortest_path_m(const sim::NavGrid& grid, int scene, int start_cell, const Eigen::Vector2d& goal,
                       const TaskRules& rules) {
  return path_length_m(grid, shortest_path(grid, start_cell, [&](int c) {
                         return rules.reached(rules.distance(scene, grid.position(c), goal));
                       }));
}

double geodesic_distance_m(const sim::NavGrid& grid, int start_cell, int goal_cell) {
  return path_length_m(grid, shortest_path(grid, start_cell, [&](int c) { return c == goal_cell; }));
}

}  // namespace hernav::task
