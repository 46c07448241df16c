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
  return judged_reward(d_t, d_next, collided, reached(d_next), false);
}

double TaskRules::judged_reward(double d_t, double d_next, bool collided, bool arrived, bool stopped) const {
  if (config_.stop_action && stopped) return arrived ? reward_given_success(config_.reward, d_t, d_next, false, true)
                                                     : config_.reward.wrong_stop;
  return reward_given_success(config_.reward, d_t, d_next, collided, arrived && !config_.stop_action);
}

double TaskRules::reward(int scene, const Eigen::Vector2f& from, const Eigen::Vector2f& to,
                         const Eigen::Vector2f& goal, bool collided, bool stopped) const {
  if (geodesic_) {
    const Eigen::Vector2d f = from.cast<double>(), t = to.cast<double>(), g = goal.cast<double>();
    return reward(scene, f, t, g, collided, stopped);
  }
  const double d_next = distance(scene, to, goal);
  return judged_reward(distance(scene, from, goal), d_next, collided, reached(d_next), stopped);
}

double TaskRules::reward(int scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                         const Eigen::Vector2d& goal, bool collided, bool stopped) const {
  const double line_t = distance(scene, from, goal), line_next = distance(scene, to, goal);
  const bool arrived = reached(line_next);
  if (geodesic_) {
    const double d_t = geodesic_->distance(scene, from, goal), d_next = geodesic_->distance(scene, to, goal);
    // Off the grid or cut off from the goal (neither happens on a room's own cells): the line.
    if (std::isfinite(d_t) && std::isfinite(d_next)) return judged_reward(d_t, d_next, collided, arrived, stopped);
  }
  return judged_reward(line_t, line_next, collided, arrived, stopped);
}

}  // namespace hernav::task
