#include "hernav/task/reward.hpp"

#include <cmath>

namespace hernav::task {

double shaped_reward(double d_t, double d_next, bool collided, double success_distance, double collision_reward) {
  if (collided) return collision_reward;
  if (within(d_next, success_distance)) return 0.0;
  if (d_next < d_t - kDistanceTolerance) return -0.1;
  if (std::abs(d_next - d_t) <= kDistanceTolerance) return -0.5;
  return -1.0 + (d_next - d_t);
}

double sparse_reward(double /*d_t*/, double d_next, bool collided, double success_distance, double collision_reward) {
  if (collided) return collision_reward;
  return within(d_next, success_distance) ? 0.0 : -1.0;
}

double reward(const RewardConfig& config, double d_t, double d_next, bool collided, double success_distance) {
  return config.kind == RewardKind::sparse
             ? sparse_reward(d_t, d_next, collided, success_distance, config.collision)
             : shaped_reward(d_t, d_next, collided, success_distance, config.collision);
}

double reward_given_success(const RewardConfig& config, double d_t, double d_next, bool collided, bool reached) {
  if (collided) return config.collision;
  if (reached) return 0.0;
  if (config.kind == RewardKind::sparse) return -1.0;
  if (d_next < d_t - kDistanceTolerance) return -0.1;
  if (std::abs(d_next - d_t) <= kDistanceTolerance) return -0.5;
  return -1.0 + (d_next - d_t);
}

}  // namespace hernav::task
