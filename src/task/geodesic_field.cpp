#include "hernav/task/geodesic_field.hpp"

#include <cmath>
#include <deque>

#include "hernav/core/error.hpp"

namespace hernav::task {

GeodesicFields::GeodesicFields(const std::vector<std::shared_ptr<const sim::SceneWorld>>& worlds) {
  for (const auto& world : worlds) {
    const sim::NavGrid& grid = *world->grid;
    Room room{world, grid.cell_count(), {}};
    if (room.cells >= kUnreachable) fail(world->scene.file.string(), ": ", room.cells, " cells, too many for geodesic shaping");
    room.steps.assign(static_cast<std::size_t>(room.cells) * static_cast<std::size_t>(room.cells), kUnreachable);
    // Searched backwards from each goal, over the moves reversed: the distance of a cell is then
    // that of its way to the goal (a blocked sweep need not be blocked the other way).
    std::vector<std::vector<int>> into(static_cast<std::size_t>(room.cells));
    for (int c = 0; c < room.cells; ++c)
      for (int d = 0; d < sim::kHeadings; ++d)
        if (const int n = grid.neighbour(c, d); n >= 0) into[static_cast<std::size_t>(n)].push_back(c);
    std::deque<int> queue;
    for (int goal = 0; goal < room.cells; ++goal) {
      std::uint16_t* field = room.steps.data() + static_cast<std::size_t>(goal) * static_cast<std::size_t>(room.cells);
      field[goal] = 0;
      queue.assign(1, goal);
      while (!queue.empty()) {
        const int c = queue.front();
        queue.pop_front();
        for (const int n : into[static_cast<std::size_t>(c)])
          if (field[n] == kUnreachable) {
            field[n] = static_cast<std::uint16_t>(field[c] + 1);
            queue.push_back(n);
          }
      }
    }
    rooms_.push_back(std::move(room));
  }
}

double GeodesicFields::distance(int scene, const Eigen::Vector2d& from, const Eigen::Vector2d& goal) const {
  const Room& room = rooms_.at(static_cast<std::size_t>(scene));
  const sim::NavGrid& grid = *room.world->grid;
  const int a = grid.cell_near(from), b = grid.cell_near(goal);
  if (a < 0 || b < 0) return NAN;
  const std::uint16_t steps = room.steps[static_cast<std::size_t>(b) * static_cast<std::size_t>(room.cells) + static_cast<std::size_t>(a)];
  return steps == kUnreachable ? NAN : steps * grid.grid_size();
}

}  // namespace hernav::task
