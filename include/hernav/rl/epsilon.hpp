// ε-greedy exploration with the thesis's decay (eq. 4.1): ε starts at 1 and is multiplied by
// (1 − 1/n) at each decay step, never going below the floor.
#pragma once
#include "hernav/rl/epsilon_config.hpp"

namespace hernav::rl {

// The schedule of a run of `episodes`: with floor_at > 0, n such that start (1 - 1/n)^(floor_at x
// episodes) = floor; otherwise the config as it is. An Error for floor_at with decay_per: step
// (a run's steps are not known ahead).
EpsilonConfig epsilon_for_run(const EpsilonConfig& config, int episodes);

class EpsilonSchedule {
 public:
  explicit EpsilonSchedule(const EpsilonConfig& config) : config_(config), epsilon_(config.start) {}
  double value() const { return epsilon_; }
  void set(double epsilon) { epsilon_ = epsilon; }
  // Call after every environment step and after every episode; the schedule decays on the one
  // its config names.
  void after_step() {
    if (config_.decay_per == EpsilonDecay::step) decay();
  }
  void after_episode() {
    if (config_.decay_per == EpsilonDecay::episode) decay();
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
