// Confidence intervals for the rates hernav reports (success, collision, time-out).
#pragma once
#include <cmath>

namespace hernav {

struct Interval {
  double low = NAN, high = NAN;  // NaN when there were no trials
};

// The Wilson score interval of a binomial proportion (Wilson 1927), 95 % by default. Unlike the
// normal approximation p ± z·sqrt(p(1-p)/n) it stays inside [0, 1] and keeps a width at 0 and at
// n successes, where evaluation rates often sit. `successes` may be fractional (a rate × trials
// that rounding left off an integer); it is rounded first.
Interval wilson_interval(double successes, double trials, double z = 1.959963984540054);

}  // namespace hernav
