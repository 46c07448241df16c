// The autoencoder on oneDNN (its convolutions' activations passed between blocks in NHWC order),
// in bf16 and in fp32, against the same model on Eigen in fp32: one training step's
// reconstruction, loss and gradient. Each layer's rounding is bounded in
// tests/nn/dnnl_layers_test.cpp; over the network's 36 convolutions bf16's errors add up to about
// 1 % of the reconstruction, fp32's to about 10^-6, far below what a wrong layout or weight order
// gives (the reconstruction of another input, errors of order 100 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hernav/ae/autoencoder.hpp"
#include "hernav/core/error.hpp"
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

Step one_step(nn::Precision precision, const nn::Tensor<float>& x, bool linear_path = false,
              nn::ConvLibrary library = nn::ConvLibrary::eigen) {
  Autoencoder<float> net(small_model(linear_path), 5);
  // The linear path starts at zero; give it weights, so that its forward products count too.
  Rng rng(6);
  for (const auto& t : net.params().tensors())
    if (t.name.starts_with("linear."))
      for (std::size_t i = 0; i < t.size; ++i) net.params().values()[t.offset + i] = static_cast<float>(0.01 * rng.normal());
  net.set_precision(precision, library);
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

nn::Tensor<float> random_images(int n, std::uint64_t seed) {
  nn::Tensor<float> x({n, 3, 32, 32});
  Rng rng(seed);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.normal());
  return x;
}

class OnednnFp32Step : public ::testing::TestWithParam<bool> {};

TEST_P(OnednnFp32Step, FollowsEigen) {
  const nn::Tensor<float> x = random_images(8, 3);
  const bool linear = GetParam();
  const Step eigen = one_step(nn::Precision::fp32, x, linear, nn::ConvLibrary::eigen);
  const Step onednn = one_step(nn::Precision::fp32, x, linear, nn::ConvLibrary::onednn);
  double worst = 0, largest = 0;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < eigen.reconstruction.size(); ++i) {
    worst = std::max(worst, std::abs(double(onednn.reconstruction[i]) - eigen.reconstruction[i]));
    largest = std::max(largest, std::abs(double(eigen.reconstruction[i])));
    differ += onednn.reconstruction[i] != eigen.reconstruction[i];
  }
  EXPECT_LT(worst / largest, 1e-5) << "reconstruction off by " << worst << " of " << largest;
  EXPECT_GT(differ, 0u) << "oneDNN gave Eigen's bits: did it run?";
  EXPECT_NEAR(onednn.loss, eigen.loss, 1e-5 * eigen.loss);
  double error = 0, size = 0;
  for (std::size_t i = 0; i < eigen.grads.size(); ++i) {
    error += (double(onednn.grads[i]) - eigen.grads[i]) * (double(onednn.grads[i]) - eigen.grads[i]);
    size += double(eigen.grads[i]) * eigen.grads[i];
  }
  EXPECT_LT(std::sqrt(error / size), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(AutoencoderOnednnFp32, OnednnFp32Step, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "LinearPath" : "TableA3"; });

TEST(AutoencoderOnednnFp32, SameBitsEveryRun) {
  const nn::Tensor<float> x = random_images(4, 4);
  const Step a = one_step(nn::Precision::fp32, x, false, nn::ConvLibrary::onednn);
  const Step b = one_step(nn::Precision::fp32, x, false, nn::ConvLibrary::onednn);
  EXPECT_EQ(a.reconstruction, b.reconstruction);
  EXPECT_EQ(a.grads, b.grads);
}

TEST(AutoencoderOnednnFp32, AnUnresolvedLibraryIsRefused) {
  Autoencoder<float> net(small_model(false), 5);
  EXPECT_THROW(net.set_precision(nn::Precision::fp32, nn::ConvLibrary::automatic), Error);
  Autoencoder<double> exact(small_model(false), 5);
  EXPECT_THROW(exact.set_precision(nn::Precision::fp32, nn::ConvLibrary::onednn), Error);
}

}  // namespace
}  // namespace hernav::ae
