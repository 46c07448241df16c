// The discrete world the agent lives in: grid cells reachable from the start (AI2-THOR's
// GetReachablePositions), four headings, and for every cell which neighbours a move reaches.
// Built once per scene from Bullet sweeps; stepping afterwards is a table look-up.
#pragma once
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "hernav/sim/collision_world.hpp"
#include "hernav/sim/scene.hpp"

namespace hernav::sim {

enum class Action : std::uint8_t { MoveAhead, RotateLeft, RotateRight, MoveBack, MoveLeft, MoveRight };
constexpr int kCoreActions = 3;
constexpr int kExtendedActions = 6;
const char* action_name(Action action);

// Headings 0..3 look along +z, -x, -z, +x: each RotateRight adds one (clockwise seen from
// above, in a right-handed world with y up).
constexpr int kHeadings = 4;

class NavGrid {
 public:
  NavGrid(const Scene& scene, const CollisionWorld& collision, double grid_size);

  int cell_count() const { return static_cast<int>(cells_.size()); }
  int pose_count() const { return cell_count() * kHeadings; }
  int start_cell() const { return start_cell_; }
  double grid_size() const { return grid_size_; }

  Eigen::Vector2d position(int cell) const;
  Eigen::Vector2i grid_coordinates(int cell) const { return cells_[static_cast<std::size_t>(cell)]; }
  // The reachable cell at grid coordinates (i, j), or -1.
  int cell_at(int i, int j) const;
  // The reachable cell whose centre is nearest to a position (to half a cell), or -1.
  int cell_near(const Eigen::Vector2d& position) const;
  // The cell one step in world direction `direction` (a heading), or -1 when the move collides.
  int neighbour(int cell, int direction) const { return neighbours_[static_cast<std::size_t>(cell)][static_cast<std::size_t>(direction)]; }

  static int pose_index(int cell, int heading) { return cell * kHeadings + heading; }
  static int pose_cell(int pose) { return pose / kHeadings; }
  static int pose_heading(int pose) { return pose % kHeadings; }

  // Where an action leads from a pose: the new pose, and whether a translation was blocked.
  struct Transition {
    int pose;
    bool collided;
  };
  Transition apply(int pose, Action action) const;

 private:
  double grid_size_;
  Eigen::Vector2d origin_;  // the start position: cell (0, 0)
  std::vector<Eigen::Vector2i> cells_;  // sorted by (j, i): a stable order for pose indices
  std::unordered_map<std::int64_t, int> index_;
  std::vector<std::array<int, kHeadings>> neighbours_;
  int start_cell_ = 0;
};

}  // namespace hernav::sim
