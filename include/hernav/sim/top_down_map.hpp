// A top-down picture of a scene: obstacles, the floor, reachable cells and the start, with a
// projection from world (x, z) to pixels that other figures (trajectories) draw on top of.
#pragma once
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vector>

#include "hernav/sim/scene_world.hpp"

namespace hernav::sim {

class MapProjection {
 public:
  MapProjection(const Eigen::Vector4d& bounds, double pixels_per_metre, int margin_px);
  // x grows to the right, z upwards, as on a floor plan seen from above.
  cv::Point2f to_pixel(const Eigen::Vector2d& xz) const;
  cv::Size size() const { return size_; }
  double scale() const { return scale_; }

 private:
  Eigen::Vector4d bounds_;
  double scale_;
  int margin_;
  cv::Size size_;
};

struct TopDownMap {
  cv::Mat image;  // BGR8
  MapProjection projection;
};

// Draws the map: floor, obstacle footprints (the colliding geometry between the step height
// and the agent's height), every reachable cell (green; orange where `held_out` marks it, as the
// task's held-out validation goals), and the start cell as a ring.
TopDownMap draw_top_down_map(const SceneWorld& world, double agent_height, double pixels_per_metre = 80.0,
                             const std::vector<char>* held_out = nullptr);

}  // namespace hernav::sim
