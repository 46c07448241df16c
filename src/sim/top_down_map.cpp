#include "hernav/sim/top_down_map.hpp"

#include <opencv2/imgproc.hpp>

#include "hernav/sim/collision_world.hpp"

namespace hernav::sim {

MapProjection::MapProjection(const Eigen::Vector4d& bounds, double pixels_per_metre, int margin_px)
    : bounds_(bounds), scale_(pixels_per_metre), margin_(margin_px) {
  size_ = cv::Size(static_cast<int>(std::ceil((bounds[2] - bounds[0]) * scale_)) + 2 * margin_,
                   static_cast<int>(std::ceil((bounds[3] - bounds[1]) * scale_)) + 2 * margin_);
}

cv::Point2f MapProjection::to_pixel(const Eigen::Vector2d& xz) const {
  return {static_cast<float>(margin_ + (xz.x() - bounds_[0]) * scale_),
          static_cast<float>(margin_ + (bounds_[3] - xz.y()) * scale_)};
}

TopDownMap draw_top_down_map(const SceneWorld& world, double agent_height, double pixels_per_metre,
                             const std::vector<char>* held_out) {
  const Scene& scene = world.scene;
  const NavGrid& grid = *world.grid;
  // Show a little beyond the navigable bounds so walls are visible.
  const double pad = 2 * grid.grid_size();
  const Eigen::Vector4d shown(scene.bounds[0] - pad, scene.bounds[1] - pad, scene.bounds[2] + pad, scene.bounds[3] + pad);
  TopDownMap map{cv::Mat(), MapProjection(shown, pixels_per_metre, 12)};
  map.image = cv::Mat(map.projection.size(), CV_8UC3, cv::Scalar(235, 235, 235));
  const cv::Point2f lo = map.projection.to_pixel({scene.bounds[0], scene.bounds[3]});
  const cv::Point2f hi = map.projection.to_pixel({scene.bounds[2], scene.bounds[1]});
  cv::rectangle(map.image, lo, hi, cv::Scalar(250, 250, 250), cv::FILLED);

  const float low = scene.floor_height + CollisionWorld::kStepHeight;
  const float high = scene.floor_height + static_cast<float>(agent_height);
  for (const auto& part : scene.parts) {
    if (!part.collide) continue;
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      cv::Point points[3];
      float min_y = 1e30f, max_y = -1e30f;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3f& p = part.positions[part.indices[t + static_cast<std::size_t>(k)]];
        min_y = std::min(min_y, p.y());
        max_y = std::max(max_y, p.y());
        const cv::Point2f px = map.projection.to_pixel({p.x(), p.z()});
        points[k] = cv::Point(static_cast<int>(std::lround(px.x)), static_cast<int>(std::lround(px.y)));
      }
      if (max_y < low || min_y > high) continue;  // under the agent's feet or over its head
      cv::fillConvexPoly(map.image, points, 3, cv::Scalar(90, 90, 90), cv::LINE_AA);
    }
  }
  const int radius = std::max(1, static_cast<int>(grid.grid_size() * pixels_per_metre * 0.18));
  for (int c = 0; c < grid.cell_count(); ++c) {
    const bool marked = held_out && (*held_out)[static_cast<std::size_t>(c)];
    cv::circle(map.image, map.projection.to_pixel(grid.position(c)), radius,
               marked ? cv::Scalar(30, 140, 240) : cv::Scalar(90, 170, 60), cv::FILLED, cv::LINE_AA);
  }
  cv::circle(map.image, map.projection.to_pixel(grid.position(grid.start_cell())),
             static_cast<int>(grid.grid_size() * pixels_per_metre * 0.45), cv::Scalar(40, 40, 220), 2, cv::LINE_AA);
  return map;
}

}  // namespace hernav::sim
