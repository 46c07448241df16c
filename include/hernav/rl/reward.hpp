// The rewards of thesis eq. 3.2 (shaped) and 3.3 (sparse), as pure functions of the distances
// before and after a step and whether it collided. The environment loop and the HER relabeller
// both call these, so a relabelled transition is scored exactly like a lived one.
#pragma once
#include <string>

#include "hernav/core/config_schema.hpp"

namespace hernav::rl {

// Grid distances are sums of float steps: compare them with this tolerance (0.36 m is exactly
// two cells of 0.18 m and must count as reached).
constexpr double kDistanceTolerance = 1e-6;

enum class RewardKind { shaped, sparse };

struct RewardConfig {
  std::string kind = "shaped";     // shaped (eq. 3.2) | sparse (eq. 3.3)
  double collision = -1.0;         // reward of a blocked move; the thesis's is -1

  RewardKind reward_kind() const { return kind == "sparse" ? RewardKind::sparse : RewardKind::shaped; }

  template <class V>
  void visit(V& v) {
    v.field("kind", kind, "shaped (thesis eq. 3.2) or sparse (eq. 3.3)", config::OneOf{"shaped", "sparse"});
    v.field("collision", collision,
            "reward of a collision: -1 in the thesis; -1/(1-gamma) (e.g. -50) removes the incentive to crash",
            config::Range{-1e6, 0.0});
  }
};

// Read as the thesis's cases in order: a collision first, then success judged on d_next, then
// closer / the same distance / farther.
double shaped_reward(double d_t, double d_next, bool collided, double success_distance, double collision_reward = -1.0);
double sparse_reward(double d_t, double d_next, bool collided, double success_distance, double collision_reward = -1.0);
double reward(const RewardConfig& config, double d_t, double d_next, bool collided, double success_distance);

inline bool within(double distance, double success_distance) {
  return distance <= success_distance + kDistanceTolerance;
}

}  // namespace hernav::rl
