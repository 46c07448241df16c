// The linear path's closed-form start: the principal components of frames whose variance is
// known, and an autoencoder started there reconstructing exactly as the linear code does, then
// learning from it.
#include <gtest/gtest.h>

#include <cmath>

#include "hernav/ae/autoencoder.hpp"
#include "hernav/ae/linear_start.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/rng.hpp"
#include "hernav/nn/loss.hpp"

namespace hernav::ae {
namespace {

ModelConfig linear_model() {
  ModelConfig c;
  c.resolution = 16;
  c.latent = 8;
  c.bottleneck_channels = 4;
  c.encoder_widths = {4, 4, 8, 8, 8, 8};
  c.encoder_strides = {2, 2, 1, 1, 1, 1};
  c.decoder_widths = {8, 8, 8, 4, 4, 3};
  c.decoder_strides = {2, 2, 1, 1, 1, 1};
  c.linear_path = true;
  return c;
}

// 16 x 16 frames: grey 128 plus a * (a left-right ramp) plus b * (a top-down ramp), a spread
// four times b's, plus a little noise.
FrameDataset two_pattern_frames(int count, std::uint64_t seed) {
  FrameDataset d;
  d.width = d.height = 16;
  d.scenes = {"synthetic"};
  Rng rng(seed);
  std::vector<std::uint8_t> rgb(16 * 16 * 3);
  for (int k = 0; k < count; ++k) {
    const double a = 40 * rng.normal(), b = 10 * rng.normal();
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x)
        for (int c = 0; c < 3; ++c) {
          const double v = 128 + a * (x - 7.5) / 7.5 + b * (y - 7.5) / 7.5 + rng.normal();
          rgb[static_cast<std::size_t>((y * 16 + x) * 3 + c)] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
        }
    d.add(0, k, 0, Eigen::Vector2f::Zero(), rgb.data());
  }
  return d;
}

TEST(LinearStart, TheLeadingComponentsAreTheFramesLargestPatterns) {
  const FrameDataset frames = two_pattern_frames(300, 1);
  std::vector<std::size_t> all(frames.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const Normalizer normalizer = Normalizer::fit(frames);
  const LinearCode code = principal_code(frames, all, normalizer, 16, 4, 7);
  ASSERT_EQ(code.basis.rows(), 3 * 16 * 16);
  ASSERT_EQ(code.basis.cols(), 4);
  EXPECT_LT((code.basis.transpose() * code.basis - Eigen::MatrixXf::Identity(4, 4)).cwiseAbs().maxCoeff(), 1e-4);
  // The first direction is the left-right ramp, the second the top-down one (channel-major inputs).
  Eigen::VectorXf ramp_x(3 * 256), ramp_y(3 * 256);
  for (int c = 0; c < 3; ++c)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        ramp_x(c * 256 + y * 16 + x) = float(x - 7.5);
        ramp_y(c * 256 + y * 16 + x) = float(y - 7.5);
      }
  EXPECT_GT(std::abs(code.basis.col(0).dot(ramp_x.normalized())), 0.99);
  EXPECT_GT(std::abs(code.basis.col(1).dot(ramp_y.normalized())), 0.99);
  // Variances in the order of the components, the first about 16 times the second (40² against 10²).
  EXPECT_GT(code.variance(0) / code.variance(1), 10.0);
  EXPECT_GT(code.variance(1), code.variance(2) * 10.0);
  // The same bits for the same seed.
  EXPECT_TRUE(principal_code(frames, all, normalizer, 16, 4, 7).basis == code.basis);
  EXPECT_THROW(principal_code(frames, {0, 1, 2}, normalizer, 16, 4, 7), Error);  // more components than frames
}

TEST(LinearStart, TheModelStartsAsTheLinearCodeAndLearnsFromThere) {
  const FrameDataset frames = two_pattern_frames(200, 2);
  std::vector<std::size_t> all(frames.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const Normalizer normalizer = Normalizer::fit(frames);
  const ModelConfig config = linear_model();
  const LinearCode code = principal_code(frames, all, normalizer, 16, config.latent, 3);
  Autoencoder<float> model(config, 5);
  model.start_linear_path(code.basis, code.mean);
  std::vector<const std::uint8_t*> batch;
  for (std::size_t i = 0; i < 8; ++i) batch.push_back(frames.frame(i));
  nn::Tensor<float> x;
  normalizer.to_input(batch, 16, 16, 16, x);
  const nn::Tensor<float>& y = model.forward(x);
  const long d = 3 * 16 * 16;
  const Eigen::Map<const Eigen::MatrixXf> inputs(x.data(), d, 8), outputs(y.data(), d, 8);
  const Eigen::MatrixXf centred = inputs.colwise() - code.mean;
  const Eigen::MatrixXf expected_z = code.basis.transpose() * centred;
  const Eigen::Map<const Eigen::MatrixXf> z(model.latent().data(), config.latent, 8);
  EXPECT_LT((z - expected_z).cwiseAbs().maxCoeff(), 1e-3);
  const Eigen::MatrixXf expected_y = (code.basis * expected_z).colwise() + code.mean;
  EXPECT_LT((outputs - expected_y).cwiseAbs().maxCoeff(), 1e-3);
  // The convolutions learn from there: the loss falls below the linear code's.
  nn::Adam<float> adam(model.params().size(), {1e-3});
  const double first = model.train_step(x, adam, 1.0);
  double last = first;
  for (int i = 0; i < 60; ++i) last = model.train_step(x, adam, 1.0);
  EXPECT_LT(last, 0.9 * first) << first << " -> " << last;
}

TEST(LinearStart, AModelWithoutTheLinearPathRefusesIt) {
  ModelConfig config = linear_model();
  config.linear_path = false;
  Autoencoder<float> model(config, 1);
  try {
    model.start_linear_path(Eigen::MatrixXf::Zero(768, 8), Eigen::VectorXf::Zero(768));
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("linear_path"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hernav::ae
