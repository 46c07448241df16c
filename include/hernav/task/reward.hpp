// The rewards of thesis eq. 3.2 (shaped) and 3.3 (sparse), as pure functions of the distances
// before and after a step and whether it collided. The environment loop and the HER relabeller
// both call these, so a relabelled transition is scored exactly like a lived one.
#pragma once
#include "hernav/task/reward_config.hpp"

namespace hernav::task {

// Grid distances are sums of float steps: compare them with this tolerance (0.36 m is exactly
// two cells of 0.18 m and must count as reached).
constexpr double kDistanceTolerance = 1e-6;

// Read as the thesis's cases in order: a collision first, then success judged on d_next, then
// closer / the same distance / farther.
double shaped_reward(double d_t, double d_next, bool collided, double success_distance, double collision_reward = -1.0);
double sparse_reward(double d_t, double d_next, bool collided, double success_distance, double collision_reward = -1.0);
double reward(const RewardConfig& config, double d_t, double d_next, bool collided, double success_distance);
// The same with success given (judged on another distance than d_t and d_next measure).
double reward_given_success(const RewardConfig& config, double d_t, double d_next, bool collided, bool reached);

inline bool within(double distance, double success_distance) {
  return distance <= success_distance + kDistanceTolerance;
}

}  // namespace hernav::task
