// The autoencoder in bf16 (its convolutions through oneDNN, bf16 activations passed between
// blocks) against the same model in fp32: one training step's reconstruction, loss and
// gradient. Each layer's rounding is bounded in tests/nn/bf16_test.cpp; over the network's 36
// convolutions the errors add up to about 1 % of the reconstruction, far below what a wrong
// layout or weight order gives (the reconstruction of another input, errors of order 100 %).
#include <gtest/gtest.h>

#include <cmath>

#include "hernav/ae/autoencoder.hpp"
#include "hernav/core/rng.hpp"
#include "hernav/nn/precision.hpp"

namespace hernav::ae {
namespace {

ModelConfig small_model(bool linear_path) {
  ModelConfig c;
  c.linear_path = linear_path;
  c.resolution = 32;
  c.latent = 16;
  c.bottleneck_channels = 4;
  c.encoder_widths = {8, 16, 16, 16, 16, 16};
  c.decoder_widths = {16, 16, 16, 8, 8, 3};
  return c;
}

struct Step {
  std::vector<float> reconstruction, grads;
  double loss = 0;
};

Step one_step(nn::Precision precision, const nn::Tensor<float>& x, bool linear_path = false) {
  Autoencoder<float> net(small_model(linear_path), 5);
  // The linear path starts at zero; give it weights, so that its forward products count too.
  Rng rng(6);
  for (const auto& t : net.params().tensors())
    if (t.name.starts_with("linear."))
      for (std::size_t i = 0; i < t.size; ++i) net.params().values()[t.offset + i] = static_cast<float>(0.01 * rng.normal());
  net.set_precision(precision);
  nn::Adam<float> adam(net.params().size(), {1e-3, 0.9, 0.999, 1e-8});
  Step s;
  const nn::Tensor<float>& y = net.forward(x);
  s.reconstruction.assign(y.data(), y.data() + y.size());
  s.loss = net.train_step(x, adam, 0.0);  // forward again, loss, backward; grads stay until the next step
  s.grads.assign(net.params().grads().begin(), net.params().grads().end());
  return s;
}

class TrainStep : public ::testing::TestWithParam<bool> {};

TEST_P(TrainStep, FollowsFp32) {
  if (!nn::cpu_has_bf16()) GTEST_SKIP() << "this CPU (" << nn::cpu_isa() << ") has no bf16 instructions";
  nn::Tensor<float> x({8, 3, 32, 32});
  Rng rng(3);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.normal());
  const bool linear = GetParam();
  const Step fp32 = one_step(nn::Precision::fp32, x, linear), bf16 = one_step(nn::Precision::bf16, x, linear);

  double worst = 0, largest = 0;
  for (std::size_t i = 0; i < fp32.reconstruction.size(); ++i) {
    worst = std::max(worst, std::abs(double(bf16.reconstruction[i]) - fp32.reconstruction[i]));
    largest = std::max(largest, std::abs(double(fp32.reconstruction[i])));
  }
  EXPECT_LT(worst / largest, 0.03) << "reconstruction off by " << worst << " of " << largest;
  EXPECT_NEAR(bf16.loss, fp32.loss, 0.01 * fp32.loss);

  // The gradient points the same way and has the same size.
  double dot = 0, a2 = 0, b2 = 0;
  for (std::size_t i = 0; i < fp32.grads.size(); ++i) {
    dot += double(fp32.grads[i]) * bf16.grads[i];
    a2 += double(fp32.grads[i]) * fp32.grads[i];
    b2 += double(bf16.grads[i]) * bf16.grads[i];
  }
  EXPECT_GT(dot / std::sqrt(a2 * b2), 0.98);
  EXPECT_NEAR(std::sqrt(b2), std::sqrt(a2), 0.05 * std::sqrt(a2));  // 3.6 % measured
}

INSTANTIATE_TEST_SUITE_P(AutoencoderBf16, TrainStep, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "LinearPath" : "TableA3"; });

TEST(AutoencoderBf16, SameBitsEveryRun) {
  if (!nn::cpu_has_bf16()) GTEST_SKIP() << "this CPU (" << nn::cpu_isa() << ") has no bf16 instructions";
  nn::Tensor<float> x({4, 3, 32, 32});
  Rng rng(4);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.normal());
  const Step a = one_step(nn::Precision::bf16, x), b = one_step(nn::Precision::bf16, x);
  EXPECT_EQ(a.reconstruction, b.reconstruction);
  EXPECT_EQ(a.grads, b.grads);
}

}  // namespace
}  // namespace hernav::ae
