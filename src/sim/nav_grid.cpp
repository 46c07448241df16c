#include "hernav/sim/nav_grid.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "hernav/core/error.hpp"

namespace hernav::sim {
namespace {

const std::array<Eigen::Vector2i, kHeadings> kSteps = {
    Eigen::Vector2i(0, 1), Eigen::Vector2i(-1, 0), Eigen::Vector2i(0, -1), Eigen::Vector2i(1, 0)};

std::int64_t key(int i, int j) { return (static_cast<std::int64_t>(i) << 32) ^ static_cast<std::uint32_t>(j); }

}  // namespace

const char* action_name(Action action) {
  switch (action) {
    case Action::MoveAhead: return "MoveAhead";
    case Action::RotateLeft: return "RotateLeft";
    case Action::RotateRight: return "RotateRight";
    case Action::MoveBack: return "MoveBack";
    case Action::MoveLeft: return "MoveLeft";
    case Action::MoveRight: return "MoveRight";
  }
  return "?";
}

NavGrid::NavGrid(const Scene& scene, const CollisionWorld& collision, double grid_size)
    : grid_size_(grid_size), origin_(scene.start) {
  const std::string where = scene.file.string();
  const auto at = [&](const Eigen::Vector2i& c) { return origin_ + grid_size_ * c.cast<double>(); };
  const double eps = 1e-6;
  const auto inside = [&](const Eigen::Vector2d& p) {
    return p.x() >= scene.bounds[0] - eps && p.x() <= scene.bounds[2] + eps && p.y() >= scene.bounds[1] - eps &&
           p.y() <= scene.bounds[3] + eps;
  };
  if (collision.overlaps(origin_))
    fail(where, ": start [", origin_.x(), ", ", origin_.y(), "] is inside an obstacle (agent radius included)");

  // Flood fill over collision-free moves; blocked moves are remembered as well.
  std::unordered_map<std::int64_t, std::array<bool, kHeadings>> open;
  std::vector<Eigen::Vector2i> found{Eigen::Vector2i(0, 0)};
  std::unordered_map<std::int64_t, bool> seen{{key(0, 0), true}};
  std::deque<Eigen::Vector2i> queue{Eigen::Vector2i(0, 0)};
  while (!queue.empty()) {
    const Eigen::Vector2i c = queue.front();
    queue.pop_front();
    std::array<bool, kHeadings> moves{};
    for (int d = 0; d < kHeadings; ++d) {
      const Eigen::Vector2i n = c + kSteps[static_cast<std::size_t>(d)];
      const Eigen::Vector2d to = at(n);
      moves[static_cast<std::size_t>(d)] = inside(to) && !collision.overlaps(to) && !collision.sweep_hits(at(c), to);
      if (moves[static_cast<std::size_t>(d)] && !seen.count(key(n.x(), n.y()))) {
        seen[key(n.x(), n.y())] = true;
        found.push_back(n);
        queue.push_back(n);
      }
    }
    open[key(c.x(), c.y())] = moves;
  }
  if (found.size() < 2) fail(where, ": start [", origin_.x(), ", ", origin_.y(), "] has no reachable neighbour (is it inside an object, or are the bounds too small?)");

  std::sort(found.begin(), found.end(), [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
    return a.y() != b.y() ? a.y() < b.y() : a.x() < b.x();
  });
  cells_ = std::move(found);
  for (std::size_t k = 0; k < cells_.size(); ++k) index_[key(cells_[k].x(), cells_[k].y())] = static_cast<int>(k);
  neighbours_.resize(cells_.size());
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const auto& moves = open.at(key(cells_[k].x(), cells_[k].y()));
    for (int d = 0; d < kHeadings; ++d) {
      const Eigen::Vector2i n = cells_[k] + kSteps[static_cast<std::size_t>(d)];
      neighbours_[k][static_cast<std::size_t>(d)] = moves[static_cast<std::size_t>(d)] ? cell_at(n.x(), n.y()) : -1;
    }
  }
  start_cell_ = cell_at(0, 0);
}

Eigen::Vector2d NavGrid::position(int cell) const {
  return origin_ + grid_size_ * cells_[static_cast<std::size_t>(cell)].cast<double>();
}

int NavGrid::cell_at(int i, int j) const {
  const auto it = index_.find(key(i, j));
  return it == index_.end() ? -1 : it->second;
}

int NavGrid::cell_near(const Eigen::Vector2d& position) const {
  const Eigen::Vector2d g = (position - origin_) / grid_size_;
  if (!g.allFinite() || g.cwiseAbs().maxCoeff() > 1e9) return -1;
  return cell_at(static_cast<int>(std::lround(g.x())), static_cast<int>(std::lround(g.y())));
}

NavGrid::Transition NavGrid::apply(int pose, Action action) const {
  const int cell = pose_cell(pose);
  const int heading = pose_heading(pose);
  int direction = heading;
  switch (action) {
    case Action::RotateLeft: return {pose_index(cell, (heading + 3) % kHeadings), false};
    case Action::RotateRight: return {pose_index(cell, (heading + 1) % kHeadings), false};
    case Action::MoveAhead: direction = heading; break;
    case Action::MoveRight: direction = (heading + 1) % kHeadings; break;
    case Action::MoveBack: direction = (heading + 2) % kHeadings; break;
    case Action::MoveLeft: direction = (heading + 3) % kHeadings; break;
  }
  const int next = neighbour(cell, direction);
  if (next < 0) return {pose, true};
  return {pose_index(next, heading), false};
}

}  // namespace hernav::sim
