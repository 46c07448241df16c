// ε-greedy exploration with the thesis's decay (eq. 4.1): ε starts at 1 and is multiplied by
// (1 − 1/n) at each decay step, never going below the floor.
#pragma once
#include <string>

#include "hernav/core/config_schema.hpp"

namespace hernav::rl {

struct EpsilonConfig {
  double start = 1.0;
  double floor = 0.01;
  double n = 1000.0;              // eq. 4.1's n: ε ← ε (1 − 1/n)
  std::string decay_per = "episode";  // the thesis leaves open whether ε decays per step or per episode

  template <class V>
  void visit(V& v) {
    v.field("start", start, "initial ε", config::Range{0.0, 1.0});
    v.field("floor", floor, "smallest ε", config::Range{0.0, 1.0});
    v.field("n", n, "eq. 4.1: ε is multiplied by (1 - 1/n) at each decay", config::Range{1.0, 1e12});
    v.field("decay_per", decay_per, "decay after every step or every episode", config::OneOf{"step", "episode"});
  }
};

class EpsilonSchedule {
 public:
  explicit EpsilonSchedule(const EpsilonConfig& config) : config_(config), epsilon_(config.start) {}
  double value() const { return epsilon_; }
  void set(double epsilon) { epsilon_ = epsilon; }
  // Call after every environment step and after every episode; the schedule decays on the one
  // its config names.
  void after_step() {
    if (config_.decay_per == "step") decay();
  }
  void after_episode() {
    if (config_.decay_per == "episode") decay();
  }

 private:
  void decay() {
    epsilon_ *= 1.0 - 1.0 / config_.n;
    if (epsilon_ < config_.floor) epsilon_ = config_.floor;
  }
  EpsilonConfig config_;
  double epsilon_;
};

}  // namespace hernav::rl
