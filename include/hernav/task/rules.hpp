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

  // task.stop_action: the index of STOP, one past the simulator's actions (NavTask sets it; copies
  // of the rules carry it). `stopped` below is whether a step's action was STOP.
  void set_stop_index(int index) { stop_index_ = config_.stop_action ? index : -1; }
  bool is_stop(int action) const { return stop_index_ >= 0 && action == stop_index_; }
  int stop_index() const { return stop_index_; }  // -1 without task.stop_action
  // Success: within the success distance on entering it (oracle stop), or by STOP within it.
  bool success(bool reached, bool stopped) const { return reached && (!config_.stop_action || stopped); }
  // A true end: success (or any STOP), or a collision under the thesis's rule.
  bool terminal(bool reached, bool collided, bool stopped = false) const {
    return (config_.stop_action ? stopped : reached) || (collided && config_.collision_ends_episode);
  }

  // The reward of a step from distance d_t to d_next (task.reward), both straight lines.
  double reward(double d_t, double d_next, bool collided) const;
  // task.reward.distance: geodesic measures the shaped reward's closer / farther along the floor
  // (NavTask sets the rooms' fields; copies of the rules, as the replay's, share them).
  void set_geodesic_fields(std::shared_ptr<const GeodesicFields> fields) { geodesic_ = std::move(fields); }
  // A goal-conditioned step's reward (lived, HER's and compute_reward): from `from` to `to`
  // towards `goal`, success judged on the straight line, closer / farther on task.reward.distance.
  // With task.stop_action, entering the success distance is no success: STOP there earns the
  // success's reward, STOP elsewhere task.reward.wrong_stop, a move its shaped (or sparse) reward.
  double reward(int scene, const Eigen::Vector2f& from, const Eigen::Vector2f& to, const Eigen::Vector2f& goal,
                bool collided, bool stopped = false) const;
  double reward(int scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to, const Eigen::Vector2d& goal,
                bool collided, bool stopped = false) const;

 private:
  // Eq. 3.2 / 3.3 from distances d_t to d_next, `arrived` within the success distance after the step.
  double judged_reward(double d_t, double d_next, bool collided, bool arrived, bool stopped) const;
  TaskConfig config_;
  int stop_index_ = -1;
  std::shared_ptr<const GeodesicFields> geodesic_;
};

}  // namespace hernav::task
