// `rl.her`: Hindsight Experience Replay's settings (the strategies are described in her.hpp).
#pragma once
#include "hernav/core/config_schema.hpp"

namespace hernav::rl {

enum class HerStrategy { thesis, final, episode, future };
constexpr auto enum_names(HerStrategy) {
  return config::names<HerStrategy>({{HerStrategy::thesis, "thesis"},
                                     {HerStrategy::final, "final"},
                                     {HerStrategy::episode, "episode"},
                                     {HerStrategy::future, "future"}});
}

struct HerConfig {
  bool enabled = true;
  HerStrategy strategy = HerStrategy::future;
  int k = 4;

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, "relabel goals with positions actually reached");
    v.field("strategy", strategy, "thesis (stored random copies), final, episode or future");
    v.field("k", k, "relabelled goals per real one: a ratio k/(k+1) (thesis: k stored copies)",
            config::Range{0, 1000});
  }
};

}  // namespace hernav::rl
