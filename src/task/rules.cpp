#include "hernav/task/rules.hpp"

#include <cmath>

#include "hernav/task/reward.hpp"

namespace hernav::task {

double TaskRules::distance(int /*scene*/, const Eigen::Vector2d& from, const Eigen::Vector2d& goal) const {
  return (from - goal).norm();
}

double TaskRules::distance(int /*scene*/, const Eigen::Vector2f& from, const Eigen::Vector2f& goal) const {
  return (from - goal).norm();
}

double TaskRules::reward(double d_t, double d_next, bool collided) const {
  return task::reward(config_.reward, d_t, d_next, collided, config_.success_distance);
}

double TaskRules::reward(int scene, const Eigen::Vector2f& from, const Eigen::Vector2f& to,
                         const Eigen::Vector2f& goal, bool collided) const {
  if (geodesic_) {
    const Eigen::Vector2d f = from.cast<double>(), t = to.cast<double>(), g = goal.cast<double>();
    return reward(scene, f, t, g, collided);
  }
  return reward(distance(scene, from, goal), distance(scene, to, goal), collided);
}

double TaskRules::reward(int scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                         const Eigen::Vector2d& goal, bool collided) const {
  if (geodesic_) {
    const double d_t = geodesic_->distance(scene, from, goal), d_next = geodesic_->distance(scene, to, goal);
    const bool arrived = reached(distance(scene, to, goal));
    // Off the grid or cut off from the goal (neither happens on a room's own cells): the line.
    if (std::isfinite(d_t) && std::isfinite(d_next))
      return reward_given_success(config_.reward, d_t, d_next, collided, arrived);
    return reward_given_success(config_.reward, distance(scene, from, goal), distance(scene, to, goal), collided, arrived);
  }
  return reward(distance(scene, from, goal), distance(scene, to, goal), collided);
}

}  // namespace hernav::task
