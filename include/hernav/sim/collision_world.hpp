// The room's obstacles in Bullet, and the agent's body: an upright cylinder. Every translation
// of the agent is a convex sweep of that cylinder from one cell centre to the next.
#pragma once
#include <Eigen/Core>

#include <memory>

#include "hernav/sim/scene.hpp"

namespace hernav::sim {

class CollisionWorld {
 public:
  // Steps lower than this above the floor (rugs, thresholds) are walked over.
  static constexpr float kStepHeight = 0.05f;

  CollisionWorld(const Scene& scene, double agent_radius, double agent_height);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // Does the agent standing at (x, z) intersect an obstacle?
  bool overlaps(const Eigen::Vector2d& position) const;
  // Does sweeping the agent from one position to another hit an obstacle on the way?
  bool sweep_hits(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;

  std::size_t obstacle_triangles() const { return triangles_; }

 private:
  struct Bullet;
  std::unique_ptr<Bullet> bullet_;
  float centre_height_;
  std::size_t triangles_ = 0;
};

}  // namespace hernav::sim
