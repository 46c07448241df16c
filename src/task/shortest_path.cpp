#include "hernav/task/shortest_path.hpp"

#include <cmath>
#include <deque>
#include <vector>

namespace hernav::task {

double shortest_path_m(const sim::NavGrid& grid, int scene, int start_cell, const Eigen::Vector2d& goal,
                       const TaskRules& rules) {
  std::vector<int> distance(static_cast<std::size_t>(grid.cell_count()), -1);
  std::deque<int> queue{start_cell};
  distance[static_cast<std::size_t>(start_cell)] = 0;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    if (rules.reached(rules.distance(scene, grid.position(c), goal)))
      return distance[static_cast<std::size_t>(c)] * grid.grid_size();
    for (int d = 0; d < sim::kHeadings; ++d) {
      const int n = grid.neighbour(c, d);
      if (n >= 0 && distance[static_cast<std::size_t>(n)] < 0) {
        distance[static_cast<std::size_t>(n)] = distance[static_cast<std::size_t>(c)] + 1;
        queue.push_back(n);
      }
    }
  }
  return NAN;
}

}  // namespace hernav::task
