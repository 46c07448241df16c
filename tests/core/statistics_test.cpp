// The Wilson interval against values computed by hand from its formula, and its behaviour at the
// edges where the normal approximation fails.
#include <gtest/gtest.h>

#include "hernav/core/error.hpp"
#include "hernav/core/statistics.hpp"

namespace hernav {
namespace {

TEST(WilsonInterval, MatchesTheFormulaAtNinetyFivePercentOfOneHundred) {
  // p = 0.95, n = 100, z = 1.96: centre (0.95 + 0.019208) / 1.038415 = 0.933355, half-width
  // 1.96 / 1.038415 * sqrt(0.000475 + 0.000096) = 0.045104.
  const Interval i = wilson_interval(95, 100);
  EXPECT_NEAR(i.low, 0.88825, 1e-4);
  EXPECT_NEAR(i.high, 0.97846, 1e-4);
}

TEST(WilsonInterval, KeepsAWidthAtNoneAndAllAndStaysInsideZeroOne) {
  const Interval none = wilson_interval(0, 10), all = wilson_interval(10, 10);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.27753, 1e-4);  // z² / (n + z²)
  EXPECT_NEAR(all.low, 1 - 0.27753, 1e-4);
  EXPECT_EQ(all.high, 1.0);
}

TEST(WilsonInterval, NarrowsWithMoreTrials) {
  const Interval hundred = wilson_interval(95, 100), five_hundred = wilson_interval(475, 500);
  EXPECT_LT(five_hundred.high - five_hundred.low, 0.5 * (hundred.high - hundred.low));
  EXPECT_LT(five_hundred.low, 0.95);
  EXPECT_GT(five_hundred.high, 0.95);
}

TEST(WilsonInterval, NoTrialsIsNoIntervalAndNonsenseIsAnError) {
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0).low));
  EXPECT_THROW(wilson_interval(11, 10), Error);
  EXPECT_THROW(wilson_interval(-3, 10), Error);
}

}  // namespace
}  // namespace hernav
