#include "hernav/ae/train_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hernav::ae {

double learning_rate_at(LrSchedule schedule, double learning_rate, long it, long iterations) {
  if (schedule == LrSchedule::constant || iterations <= 1) return learning_rate;
  constexpr double floor = 0.01;
  const double progress = std::clamp(static_cast<double>(it) / static_cast<double>(iterations - 1), 0.0, 1.0);
  return learning_rate * (floor + (1 - floor) * 0.5 * (1 + std::cos(std::numbers::pi * progress)));
}

}  // namespace hernav::ae
