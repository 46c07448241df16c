// The depth strip: each block holds its nearest depth, clipped and scaled; blocks cover the image
// row by row; images smaller than the strip are refused; codes and strips join pose by pose.
#include <gtest/gtest.h>

#include <vector>

#include "hernav/core/error.hpp"
#include "hernav/task/depth_strip.hpp"
#include "hernav/task/observation.hpp"

namespace hernav {
namespace {

TEST(DepthStrip, EachBlockIsItsNearestDepthClippedAndScaled) {
  // 4 x 2 pixels into 2 columns x 2 rows: blocks of 2 x 1 pixels.
  const std::vector<float> depth = {3.0f, 0.5f, 1.0f, 1.5f,   // top row
                                    9.0f, 8.0f, 0.2f, 7.0f};  // bottom row
  task::DepthStripConfig config;
  config.columns = 2;
  config.rows = 2;
  config.max_m = 2.0;
  std::vector<float> out(4, -1.0f);
  task::pool_depth_strip(depth.data(), 4, 2, config, out.data());
  EXPECT_FLOAT_EQ(out[0], 0.25f);  // min(3, 0.5) / 2
  EXPECT_FLOAT_EQ(out[1], 0.5f);   // min(1, 1.5) / 2
  EXPECT_FLOAT_EQ(out[2], 1.0f);   // min(9, 8) clipped at 2
  EXPECT_FLOAT_EQ(out[3], 0.1f);   // 0.2 / 2
}

TEST(DepthStrip, UnevenBlocksCoverEveryPixelOnce) {
  // 5 pixels into 2 columns: [0, 2) and [2, 5). A near pixel anywhere shows in exactly its block.
  task::DepthStripConfig config;
  config.columns = 2;
  config.max_m = 10.0;
  for (int near = 0; near < 5; ++near) {
    std::vector<float> depth(5, 10.0f);
    depth[static_cast<std::size_t>(near)] = 1.0f;
    std::vector<float> out(2);
    task::pool_depth_strip(depth.data(), 5, 1, config, out.data());
    EXPECT_FLOAT_EQ(out[near < 2 ? 0 : 1], 0.1f) << near;
    EXPECT_FLOAT_EQ(out[near < 2 ? 1 : 0], 1.0f) << near;
  }
}

TEST(DepthStrip, AnImageSmallerThanTheStripIsRefused) {
  task::DepthStripConfig config;
  config.columns = 8;
  const std::vector<float> depth(4, 1.0f);
  std::vector<float> out(8);
  EXPECT_THROW(task::pool_depth_strip(depth.data(), 4, 1, config, out.data()), Error);
  EXPECT_EQ(config.size(), 8);
  config.columns = 0;
  EXPECT_EQ(config.size(), 0) << "off: no numbers, whatever rows says";
}

TEST(DepthStrip, CodesAndStripsJoinPoseByPoseAndTheObservationCarriesBoth) {
  task::LatentTable codes(2), strips(1);
  const int a = codes.add_scene(2), b = strips.add_scene(2);
  for (int p = 0; p < 2; ++p) {
    codes.code(a, p)[0] = 10.0f * p;
    codes.code(a, p)[1] = 10.0f * p + 1;
    strips.code(b, p)[0] = 0.5f + p;
  }
  const task::LatentTable joined = task::join_columns(codes, strips);
  ASSERT_EQ(joined.dim(), 3);
  EXPECT_EQ(std::vector<float>(joined.code(0, 1), joined.code(0, 1) + 3), (std::vector<float>{10.0f, 11.0f, 1.5f}));
  task::LatentTable other(1);
  other.add_scene(3);
  EXPECT_THROW(task::join_columns(codes, other), Error) << "another pose count";

  // A blind agent's observation zeroes the code and keeps the strip.
  task::ObservationLayout layout{2, false, 3, task::GoalFrame::world, false, 1};
  std::vector<float> out(static_cast<std::size_t>(layout.size()), -1.0f);
  task::write_observation(layout, joined.code(0, 1), {0, 0}, 0, {4, 5}, 1, out.data());
  EXPECT_EQ(out, (std::vector<float>{0.0f, 0.0f, 1.5f, 4.0f, 5.0f, 0.0f, 1.0f, 0.0f}));
}

}  // namespace
}  // namespace hernav
