#include "hernav/task/rules.hpp"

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
  return reward(distance(scene, from, goal), distance(scene, to, goal), collided);
}

double TaskRules::reward(int scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                         const Eigen::Vector2d& goal, bool collided) const {
  return reward(distance(scene, from, goal), distance(scene, to, goal), collided);
}

}  // namespace hernav::task
