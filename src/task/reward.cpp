#include "hernav/task/reward.hpp"

#include <cmath>

namespace hernav::task {
namespace {

// Eq. 3.2 (shaped) and 3.3 (sparse) in the thesis's order: a collision, success, then closer /
// the same distance / farther. Every reward below is this one with success judged its way.
double thesis_reward(RewardKind kind, double collision_reward, double d_t, double d_next, bool collided, bool reached) {
  if (collided) return collision_reward;
  if (reached) return 0.0;
  if (kind == RewardKind::sparse) return -1.0;
  if (d_next < d_t - kDistanceTolerance) return -0.1;
  if (std::abs(d_next - d_t) <= kDistanceTolerance) return -0.5;
  return -1.0 + (d_next - d_t);
}

}  // namespace

double shaped_reward(double d_t, double d_next, bool collided, double success_distance, double collision_reward) {
  return thesis_reward(RewardKind::shaped, collision_reward, d_t, d_next, collided, within(d_next, success_distance));
}

double sparse_reward(double d_t, double d_next, bool collided, double success_distance, double collision_reward) {
  return thesis_reward(RewardKind::sparse, collision_reward, d_t, d_next, collided, within(d_next, success_distance));
}

double reward(const RewardConfig& config, double d_t, double d_next, bool collided, double success_distance) {
  return reward_given_success(config, d_t, d_next, collided, within(d_next, success_distance));
}

double reward_given_success(const RewardConfig& config, double d_t, double d_next, bool collided, bool reached) {
  return thesis_reward(config.kind, config.collision, d_t, d_next, collided, reached);
}

}  // namespace hernav::task
