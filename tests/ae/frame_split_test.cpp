// The training rooms' frames split into those trained on and those held out to choose the best
// checkpoint (ae.train.validation_frames).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "hernav/ae/frame_dataset.hpp"

namespace hernav {
namespace {

TEST(FrameSplit, HoldsOutTheShareAskedForTheSameEveryTime) {
  const ae::FrameSplit split = ae::split_frames(1000, 0.1);
  EXPECT_EQ(split.validation.size(), 100u);
  EXPECT_EQ(split.train.size(), 900u);
  std::set<std::size_t> all(split.train.begin(), split.train.end());
  for (const auto i : split.validation) EXPECT_TRUE(all.insert(i).second) << i << " in both";
  EXPECT_EQ(all.size(), 1000u);
  EXPECT_EQ(*all.rbegin(), 999u);
  EXPECT_TRUE(std::is_sorted(split.validation.begin(), split.validation.end()));
  // Not a block at one end: held-out frames come from every part of the split (its rooms).
  EXPECT_LT(split.validation.front(), 100u);
  EXPECT_GT(split.validation.back(), 900u);
  EXPECT_EQ(ae::split_frames(1000, 0.1).validation, split.validation);
  EXPECT_NE(ae::split_frames(1001, 0.1).validation, split.validation);
  EXPECT_TRUE(ae::split_frames(1000, 0.0).validation.empty());
  EXPECT_EQ(ae::split_frames(7, 0.5).validation.size(), 4u);  // round(3.5)
}

}  // namespace
}  // namespace hernav
