// ae.train.lr_schedule: constant keeps the step size; cosine starts at it, falls without rising,
// passes half way at the middle and ends at 1 % of it on the last iteration.
#include <gtest/gtest.h>

#include "hernav/ae/train_config.hpp"

namespace hernav::ae {
namespace {

TEST(LrSchedule, ConstantKeepsTheStepSize) {
  for (const long it : {0L, 500L, 999L}) EXPECT_EQ(learning_rate_at(LrSchedule::constant, 1e-3, it, 1000), 1e-3);
}

TEST(LrSchedule, CosineFallsFromTheStepSizeToAHundredthOfIt) {
  const double lr = 2e-3;
  const long n = 1001;
  EXPECT_DOUBLE_EQ(learning_rate_at(LrSchedule::cosine, lr, 0, n), lr);
  EXPECT_NEAR(learning_rate_at(LrSchedule::cosine, lr, 500, n), lr * (0.01 + 0.99 * 0.5), 1e-15);
  EXPECT_DOUBLE_EQ(learning_rate_at(LrSchedule::cosine, lr, n - 1, n), lr * 0.01);
  EXPECT_DOUBLE_EQ(learning_rate_at(LrSchedule::cosine, lr, n + 50, n), lr * 0.01);  // resumed past the end
  for (long it = 1; it < n; ++it)
    ASSERT_LE(learning_rate_at(LrSchedule::cosine, lr, it, n), learning_rate_at(LrSchedule::cosine, lr, it - 1, n));
}

}  // namespace
}  // namespace hernav::ae
