#include <gtest/gtest.h>

#include "hernav/ae/autoencoder.hpp"
#include "hernav/pipeline/config.hpp"
#include "../support/scoped_threads.hpp"

namespace hernav::ae {
namespace {

// torch_reference.py's AE(res) has exactly these parameter counts.
TEST(Autoencoder, ThesisModelHasTorchReferenceParameterCounts) {
  ModelConfig c;
  c.resolution = 64;
  EXPECT_EQ(Autoencoder<float>(c).params().size(), 2789643u);
  c.resolution = 128;
  EXPECT_EQ(Autoencoder<float>(c).params().size(), 3674571u);
}

ModelConfig small() {
  ModelConfig c;
  c.resolution = 32;
  c.latent = 16;
  c.bottleneck_channels = 4;
  c.encoder_widths = {4, 4, 8, 8, 8, 8};
  c.decoder_widths = {8, 8, 8, 4, 4, 3};
  return c;
}

TEST(Autoencoder, ShapesAndEncodeAgreeWithForward) {
  Autoencoder<float> net(small(), 2);
  nn::Tensor<float> x({3, 3, 32, 32});
  Rng rng(1);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.uniform());
  const nn::Tensor<float>& y = net.forward(x);
  EXPECT_EQ(y.shape(), x.shape());
  const nn::Tensor<float> z = net.latent();
  EXPECT_EQ(z.shape(), (nn::Shape{3, 16}));
  const nn::Tensor<float>& z2 = net.encode(x);
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_EQ(z[i], z2[i]);
}

TEST(Autoencoder, LearnsToReconstructAFixedBatch) {
  Autoencoder<float> net(small(), 3);
  nn::Tensor<float> x({4, 3, 32, 32});
  for (int n = 0; n < 4; ++n)  // smooth images: a colour gradient per image
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < 32 * 32; ++i)
        x[(n * 3 + c) * 1024 + i] = static_cast<float>(0.5 + 0.4 * std::sin(0.1 * (n + 1) * (i % 32) + c + 0.05 * (i / 32)));
  nn::Adam<float> adam(net.params().size(), {2e-3});
  const double first = net.train_step(x, adam, 1.0);
  double last = first;
  for (int i = 0; i < 300; ++i) last = net.train_step(x, adam, 1.0);
  EXPECT_LT(last, 0.1 * first) << first << " -> " << last;
}

// The convolutions' weight gradients, the loss and Adam are summed and cut the same way on any
// thread count (nn/conv.cpp, loss.cpp, optim.cpp): train-ae gives the same bits on one thread or
// two. The 64-pixel default model, large enough for every threaded path.
class ThreadCount : public ::testing::TestWithParam<bool> {};

TEST_P(ThreadCount, TrainStepsGiveTheSameBitsOnOneThreadOrTwo) {
  ModelConfig c;
  c.resolution = 64;
  c.linear_path = GetParam();
  nn::Tensor<float> x({6, 3, 64, 64});
  Rng rng(7);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.uniform());
  std::vector<float> params[2];
  std::vector<double> losses[2];
  for (const int threads : {1, 2}) {
    const test::ScopedThreads scoped(threads);
    Autoencoder<float> net(c, 5);
    nn::Adam<float> adam(net.params().size(), {1e-3});
    for (int step = 0; step < 2; ++step) losses[threads - 1].push_back(net.train_step(x, adam, 1.0));
    const auto values = net.params().values();
    params[threads - 1].assign(values.begin(), values.end());
  }
  EXPECT_EQ(losses[0], losses[1]);
  ASSERT_EQ(params[0].size(), params[1].size());
  EXPECT_TRUE(params[0] == params[1]);
}

INSTANTIATE_TEST_SUITE_P(Autoencoder, ThreadCount, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "LinearPath" : "TableA3"; });

// The linear path is one weight used both ways plus two biases, registered after table A.3's
// tensors: that part keeps the layout that checkpoints without the path hold.
TEST(Autoencoder, LinearPathAddsOneTiedWeight) {
  ModelConfig c = small();
  const std::size_t without = Autoencoder<float>(c).params().size();
  c.linear_path = true;
  Autoencoder<float> net(c, 2);
  const std::size_t pixels = 3 * 32 * 32;
  EXPECT_EQ(net.params().size(), without + pixels * 16 + 16 + pixels);
  const auto& tensors = net.params().tensors();
  EXPECT_EQ(tensors[tensors.size() - 3].name, "linear.weight");
  EXPECT_EQ(tensors[tensors.size() - 3].offset, without);
  EXPECT_EQ(tensors.back().name, "linear.input_bias");
}

TEST(ModelConfig, RejectsInconsistentSizes) {
  ModelConfig c = small();
  c.resolution = 48;  // not divisible by 32
  EXPECT_THROW(c.validate(), Error);
  c = small();
  c.decoder_strides = {2, 2, 2, 2, 1, 1};
  try {
    c.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the decoder upsamples by 16 but the encoder downsamples by 32"),
              std::string::npos)
        << e.what();
  }
  c = small();
  c.encoder_widths = {4, 4.5, 8, 8, 8, 8};
  EXPECT_THROW(c.validate(), Error);
}

TEST(ModelConfig, ReadFromTheAeSectionOfAConfig) {
  const pipeline::Config config = pipeline::load_config(
      "", {"ae.model.resolution=64", "ae.model.encoder_widths=[2, 2, 2, 2, 2, 2]", "rl.network.lstm_units=32"});
  EXPECT_EQ(config.ae.model.resolution, 64);
  EXPECT_EQ(config.ae.model.ints(config.ae.model.encoder_widths), (std::vector<int>{2, 2, 2, 2, 2, 2}));
  EXPECT_EQ(config.rl.network.lstm_units, 32);
}

}  // namespace
}  // namespace hernav::ae
