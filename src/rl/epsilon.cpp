#include "hernav/rl/epsilon.hpp"

#include <algorithm>
#include <cmath>

#include "hernav/core/error.hpp"

namespace hernav::rl {

EpsilonConfig epsilon_for_run(const EpsilonConfig& config, int episodes) {
  if (config.floor_at <= 0) return config;
  if (config.decay_per != EpsilonDecay::episode)
    fail("rl.epsilon.floor_at needs rl.epsilon.decay_per: episode (a run's steps are not known ahead)");
  EpsilonConfig c = config;
  if (!(config.floor > 0 && config.floor < config.start)) return c;  // nothing to decay towards
  const double decays = std::max(1.0, config.floor_at * episodes);
  // start (1 - 1/n)^decays = floor  <=>  1 - 1/n = (floor / start)^(1 / decays)
  c.n = 1.0 / (1.0 - std::pow(config.floor / config.start, 1.0 / decays));
  return c;
}

}  // namespace hernav::rl
