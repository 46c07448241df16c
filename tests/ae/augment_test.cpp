// The autoencoder's training-time augmentation: mirroring is an exact left-right flip of about
// half the images, the colour jitter is an affine change per image and channel, and off is off.
#include <gtest/gtest.h>

#include "hernav/ae/augment.hpp"

namespace hernav::ae {
namespace {

nn::Tensor<float> ramp_batch(int n) {
  nn::Tensor<float> x;
  x.resize({n, 3, 4, 5});
  for (std::size_t i = 0; i < x.size(); ++i) x.data()[i] = static_cast<float>(i % 97) * 0.01f;
  return x;
}

float at(const nn::Tensor<float>& x, int i, int c, int row, int col) {
  return x.data()[((static_cast<std::size_t>(i) * 3 + static_cast<std::size_t>(c)) * 4 + static_cast<std::size_t>(row)) * 5 +
                  static_cast<std::size_t>(col)];
}

TEST(Augment, OffLeavesTheBatchAsItIs) {
  const auto before = ramp_batch(6);
  auto x = before;
  Rng rng(1);
  augment_batch(x, AugmentConfig{}, rng);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x.data()[i], before.data()[i]);
}

TEST(Augment, FlipMirrorsAboutHalfTheImagesExactly) {
  const int n = 400;
  const auto before = ramp_batch(n);
  auto x = before;
  Rng rng(2);
  AugmentConfig config;
  config.flip = true;
  augment_batch(x, config, rng);
  int flipped = 0;
  for (int i = 0; i < n; ++i) {
    bool same = true, mirrored = true;
    for (int c = 0; c < 3; ++c)
      for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 5; ++col) {
          same = same && at(x, i, c, row, col) == at(before, i, c, row, col);
          mirrored = mirrored && at(x, i, c, row, col) == at(before, i, c, row, 4 - col);
        }
    ASSERT_TRUE(same || mirrored) << "image " << i << " is neither itself nor its mirror";
    flipped += mirrored && !same;
  }
  EXPECT_GT(flipped, n * 2 / 5);
  EXPECT_LT(flipped, n * 3 / 5);
}

TEST(Augment, JitterIsOneAffineMapPerImageAndChannelWithinItsBounds) {
  const auto before = ramp_batch(50);
  auto x = before;
  Rng rng(3);
  AugmentConfig config;
  config.brightness = 0.3;
  config.contrast = 0.2;
  augment_batch(x, config, rng);
  bool changed = false;
  for (int i = 0; i < 50; ++i)
    for (int c = 0; c < 3; ++c) {
      // Two pixels with different values give the scale and offset; every other pixel must fit them.
      const float a0 = at(before, i, c, 0, 0), a1 = at(before, i, c, 0, 1);
      const float scale = (at(x, i, c, 0, 1) - at(x, i, c, 0, 0)) / (a1 - a0);
      const float offset = at(x, i, c, 0, 0) - scale * a0;
      EXPECT_GE(scale, 0.8f - 1e-4f);
      EXPECT_LE(scale, 1.2f + 1e-4f);
      EXPECT_LE(std::abs(offset), 0.3f + 1e-4f);
      changed = changed || std::abs(scale - 1) > 1e-3f || std::abs(offset) > 1e-3f;
      for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 5; ++col)
          EXPECT_NEAR(at(x, i, c, row, col), scale * at(before, i, c, row, col) + offset, 1e-4f);
    }
  EXPECT_TRUE(changed);
}

}  // namespace
}  // namespace hernav::ae
