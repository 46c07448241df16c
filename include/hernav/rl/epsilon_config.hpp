// `rl.epsilon`: ε-greedy exploration's schedule (thesis eq. 4.1; the schedule itself is epsilon.hpp).
#pragma once
#include "hernav/core/config_schema.hpp"

namespace hernav::rl {

// rl.epsilon.decay_per: the thesis leaves open whether ε decays per step or per episode.
enum class EpsilonDecay { step, episode };
constexpr auto enum_names(EpsilonDecay) {
  return config::names<EpsilonDecay>({{EpsilonDecay::step, "step"}, {EpsilonDecay::episode, "episode"}});
}

struct EpsilonConfig {
  double start = 1.0;
  double floor = 0.01;
  double n = 1000.0;                                 // eq. 4.1's n: ε ← ε (1 − 1/n)
  EpsilonDecay decay_per = EpsilonDecay::episode;    // step | episode
  // > 0: n is chosen so that ε reaches the floor after this share of rl.train.episodes (eq. 4.1's
  // n = 150 reaches 0.01 at episode ~690 whatever the run's length: 97 % of a 24,000-episode run
  // is then near-greedy).
  double floor_at = 0;

  template <class V>
  void visit(V& v) {
    v.field("start", start, "initial ε", config::Range{0.0, 1.0});
    v.field("floor", floor, "smallest ε", config::Range{0.0, 1.0});
    v.field("n", n, "eq. 4.1: ε is multiplied by (1 - 1/n) at each decay", config::Range{1.0, 1e12});
    v.field("decay_per", decay_per, "decay after every step or every episode");
    v.field("floor_at", floor_at,
            "reach the floor after this share of rl.train.episodes (0: use n); needs decay_per: episode",
            config::Range{0.0, 1.0});
  }
};

}  // namespace hernav::rl
