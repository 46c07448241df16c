// Distances along the floor between every two cells of each room (breadth-first over the grid's
// moves), so that a shaped reward can measure closer and farther the way the agent has to walk:
// the straight line punishes a detour round furniture. HER relabels goals with any reached cell,
// so every cell's field is kept: a room of 600 cells holds 360,000 two-byte entries (0.7 MB).
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

#include "hernav/sim/scene_world.hpp"

namespace hernav::task {

class GeodesicFields {
 public:
  explicit GeodesicFields(const std::vector<std::shared_ptr<const sim::SceneWorld>>& worlds);

  // Metres along the floor from the cell nearest `from` to the cell nearest `goal` in room
  // `scene`; NaN when either is off the grid or the two are not connected.
  double distance(int scene, const Eigen::Vector2d& from, const Eigen::Vector2d& goal) const;

 private:
  struct Room {
    std::shared_ptr<const sim::SceneWorld> world;
    int cells = 0;
    std::vector<std::uint16_t> steps;  // steps[goal * cells + cell]; kUnreachable: not connected
  };
  static constexpr std::uint16_t kUnreachable = 0xFFFF;
  std::vector<Room> rooms_;
};

}  // namespace hernav::task
