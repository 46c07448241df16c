#include "hernav/core/statistics.hpp"

#include <algorithm>

#include "hernav/core/error.hpp"

namespace hernav {

Interval wilson_interval(double successes, double trials, double z) {
  if (!(trials >= 0) || !(successes >= -0.5) || successes > trials + 0.5)
    fail("wilson_interval: ", successes, " successes of ", trials, " trials");
  if (trials == 0) return {};
  const double k = std::round(successes), p = k / trials, z2 = z * z;
  const double centre = (p + z2 / (2 * trials)) / (1 + z2 / trials);
  const double half = z / (1 + z2 / trials) * std::sqrt(p * (1 - p) / trials + z2 / (4 * trials * trials));
  // At none and at all the bound is exactly 0 or 1 (rounding would leave it a hair inside).
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == trials ? 1.0 : std::min(1.0, centre + half)};
}

}  // namespace hernav
