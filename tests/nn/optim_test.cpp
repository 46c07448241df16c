#include <gtest/gtest.h>

#include "hernav/nn/activation.hpp"
#include "hernav/nn/dense.hpp"
#include "hernav/nn/loss.hpp"
#include "hernav/nn/optim.hpp"

namespace hernav::nn {
namespace {

// Two steps worked by hand (torch.optim.Adam, lr 0.1):
//   t=1, g=(0.5, -0.1): m=(0.05, -0.01), v=(2.5e-4, 1e-5), m^=g, v^=g^2 -> p -= 0.1 sign(g)
//   t=2, g=(-0.3, 0.2): m=(0.015, 0.011), v=(3.3975e-4, 4.999e-5)
//        p0 = 0.9 - 0.1 (0.015 / 0.19) / sqrt(3.3975e-4 / 0.001999) = 0.88085020
TEST(Adam, MatchesHandComputedSteps) {
  std::vector<double> p{1.0, -2.0};
  Adam<double> adam(2, {0.1, 0.9, 0.999, 1e-8});
  const std::vector<double> g1{0.5, -0.1}, g2{-0.3, 0.2};
  adam.step(p, g1);
  EXPECT_NEAR(p[0], 0.900000002, 1e-12);
  EXPECT_NEAR(p[1], -1.90000001, 1e-12);
  adam.step(p, g2);
  EXPECT_NEAR(p[0], 0.8808501989417752, 1e-12);
  EXPECT_NEAR(p[1], -1.9366103603884888, 1e-12);
  EXPECT_EQ(adam.steps(), 2);
  EXPECT_NEAR(adam.first_moment()[0], 0.015, 1e-15);
  EXPECT_NEAR(adam.second_moment()[1], 4.999e-5, 1e-15);
}

TEST(Adam, RejectsBuffersOfAnotherSize) {
  std::vector<float> p(3), g(3);
  Adam<float> adam(2);
  EXPECT_THROW(adam.step(p, g), Error);
}

TEST(Clipping, ByValueAndByGlobalNorm) {
  std::vector<float> g{3.0f, -0.5f, -4.0f};
  clip_by_value(std::span<float>(g), 1.0f);
  EXPECT_EQ(g, (std::vector<float>{1.0f, -0.5f, -1.0f}));
  std::vector<double> h{3.0, 4.0};
  EXPECT_DOUBLE_EQ(clip_by_global_norm(std::span<double>(h), 1.0), 5.0);
  EXPECT_NEAR(h[0], 0.6, 1e-15);
  EXPECT_NEAR(h[1], 0.8, 1e-15);
  EXPECT_DOUBLE_EQ(clip_by_global_norm(std::span<double>(h), 10.0), 1.0);  // under the limit: unchanged
  EXPECT_NEAR(h[0], 0.6, 1e-15);
}

TEST(Polyak, MixesOnlineIntoTarget) {
  std::vector<float> target{1.0f, 2.0f};
  const std::vector<float> online{3.0f, -2.0f};
  polyak_update(std::span<float>(target), std::span<const float>(online), 0.25);
  EXPECT_FLOAT_EQ(target[0], 1.5f);
  EXPECT_FLOAT_EQ(target[1], 1.0f);
}

TEST(Loss, HuberIsQuadraticInsideAndLinearOutside) {
  const std::vector<double> p{0.5, 3.0, -2.0}, t{0.0, 0.0, 0.0}, mask{1.0, 1.0, 0.0};
  std::vector<double> g(3);
  const double l = regression_loss<double>(LossKind::huber, p, t, mask, g, 1.0);
  EXPECT_DOUBLE_EQ(l, (0.125 + 2.5) / 2);
  EXPECT_DOUBLE_EQ(g[0], 0.25);
  EXPECT_DOUBLE_EQ(g[1], 0.5);
  EXPECT_DOUBLE_EQ(g[2], 0.0);  // masked
}

// Learning smoke test: a 2-16-1 network fits y = sin(x0) + x0 x1 on 64 fixed points.
TEST(Learning, TinyNetworkFitsAFixedProblem) {
  Params<float> params;
  Dense<float> fc1(params, "fc1", 2, 32), fc2(params, "fc2", 32, 1);
  Relu<float> relu;
  Rng rng(5);
  fc1.init(rng);
  fc2.init(rng);
  Tensor<float> x({64, 2}), y({64, 1}), grad;
  for (int i = 0; i < 64; ++i) {
    const float a = static_cast<float>(rng.uniform(-2, 2)), b = static_cast<float>(rng.uniform(-2, 2));
    x[2 * i] = a, x[2 * i + 1] = b;
    y[i] = std::sin(a) + a * b;
  }
  Adam<float> adam(params.size(), {1e-2});
  double first = 0, last = 0;
  for (int step = 0; step < 1500; ++step) {
    params.zero_grad();
    Tensor<float>& h = fc1.forward(x);
    relu.forward(h);
    const Tensor<float>& out = fc2.forward(h);
    const double loss = mse_loss(out, y, grad);
    if (step == 0) first = loss;
    last = loss;
    Tensor<float>& dh = fc2.backward(grad);
    relu.backward(fc1.forward_output(), dh);
    fc1.backward(dh);
    adam.step(params.values(), params.grads());
  }
  EXPECT_LT(last, 0.1 * first) << "loss went from " << first << " to " << last;
}

}  // namespace
}  // namespace hernav::nn
