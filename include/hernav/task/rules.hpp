// The task's rules as functions: the one distance that rewards, success and SPL are judged by,
// the reward of a step towards a goal (thesis eq. 3.2 / 3.3), and whether a step ends the
// episode. Lived steps (NavTask), HER's relabelled ones (the replay) and the Python package's
// compute_reward all ask this class, so a relabelled transition is scored exactly like a lived
// one, and another distance (geodesic) is a change here alone.
#pragma once
#include <Eigen/Core>

#include <memory>

#include "hernav/task/geodesic_field.hpp"
#include "hernav/task/reward.hpp"
#include "hernav/task/task_config.hpp"

namespace hernav::task {

class TaskRules {
 public:
  explicit TaskRules(const TaskConfig& config) : config_(config) {}
  const TaskConfig& config() const { return config_; }
  double success_distance() const { return config_.success_distance; }

  // Metres from `from` to `goal` in room `scene` (the straight line). The float overload is the
  // replay's: its positions are floats, and its distances are computed in float as they always were.
  double distance(int scene, const Eigen::Vector2d& from, const Eigen::Vector2d& goal) const;
  double distance(int scene, const Eigen::Vector2f& from, const Eigen::Vector2f& goal) const;

  bool reached(double distance) const { return within(distance, config_.success_distance); }
  bool reached(int scene, const Eigen::Vector2f& position, const Eigen::Vector2f& goal) const {
    return reached(distance(scene, position, goal));
  }
  // A true end: success, or a collision under the thesis's rule.
  bool terminal(bool reached, bool collided) const { return reached || (collided && config_.collision_ends_episode); }

  // The reward of a step from distance d_t to d_next (task.reward), both straight lines.
  double reward(double d_t, double d_next, bool collided) const;
  // task.reward.distance: geodesic measures the shaped reward's closer / farther along the floor
  // (NavTask sets the rooms' fields; copies of the rules, as the replay's, share them).
  void set_geodesic_fields(std::shared_ptr<const GeodesicFields> fields) { geodesic_ = std::move(fields); }
  // A goal-conditioned step's reward (lived, HER's and compute_reward): from `from` to `to`
  // towards `goal`, success judged on the straight line, closer / farther on task.reward.distance.
  double reward(int scene, const Eigen::Vector2f& from, const Eigen::Vector2f& to, const Eigen::Vector2f& goal,
                bool collided) const;
  double reward(int scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to, const Eigen::Vector2d& goal,
                bool collided) const;

 private:
  TaskConfig config_;
  std::shared_ptr<const GeodesicFields> geodesic_;
};

}  // namespace hernav::task
