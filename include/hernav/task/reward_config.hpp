// `task.reward`: which of the thesis's rewards (eq. 3.2 shaped, eq. 3.3 sparse) and the collision's.
#pragma once
#include "hernav/core/config_schema.hpp"

namespace hernav::task {

enum class RewardKind { shaped, sparse };
constexpr auto enum_names(RewardKind) {
  return config::names<RewardKind>({{RewardKind::shaped, "shaped"}, {RewardKind::sparse, "sparse"}});
}

// task.reward.distance: what the shaped reward's closer / farther cases measure.
enum class ShapingDistance { euclidean, geodesic };
constexpr auto enum_names(ShapingDistance) {
  return config::names<ShapingDistance>({{ShapingDistance::euclidean, "euclidean"}, {ShapingDistance::geodesic, "geodesic"}});
}

struct RewardConfig {
  RewardKind kind = RewardKind::shaped;  // shaped (eq. 3.2) | sparse (eq. 3.3)
  ShapingDistance distance = ShapingDistance::euclidean;  // the thesis's straight line, or the way along the floor
  double collision = -1.0;               // reward of a blocked move; the thesis's is -1
  double wrong_stop = -5.0;              // reward of STOP away from the goal (task.stop_action)

  template <class V>
  void visit(V& v) {
    v.field("kind", kind, "shaped (thesis eq. 3.2) or sparse (eq. 3.3)");
    v.field("distance", distance,
            "what the shaped reward's closer/farther measures: euclidean (thesis) or geodesic (the grid's shortest "
            "way, so a detour round furniture is not punished); success is judged on the straight line either way");
    v.field("collision", collision,
            "reward of a collision: -1 in the thesis; -1/(1-gamma) (e.g. -50) removes the incentive to crash",
            config::Range{-1e6, 0.0});
    v.field("wrong_stop", wrong_stop,
            "with task.stop_action, the reward of STOP away from the goal; -5 is the return of a step closer "
            "(-0.1) forever at gamma 0.98, so that giving up is never cheaper than walking on",
            config::Range{-1e6, 0.0});
  }
};

}  // namespace hernav::task
