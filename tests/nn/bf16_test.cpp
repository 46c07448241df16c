// The bf16 convolutions (oneDNN) against the fp32 ones (Eigen) on random inputs, forward and
// backward, for every layer kind and stride the autoencoders use.
//
// Tolerance, from bf16's 8-bit mantissa: rounding an operand to bf16 changes it by at most
// u = 2^-9 of its size, so a product of two rounded operands is off by at most (2u + u²)|a||b|,
// and a sum of such products, accumulated in fp32 (2^-24 per addition, negligible here), by at
// most 2u Σ|a_i||b_i|. Each output element y = Σ a_i b_i is therefore checked against
//   |y_bf16 - y_fp32| <= 2^-7 Σ|a_i||b_i| + 1e-6      (2^-7 = 2 x 2u, for slack)
// where Σ|a_i||b_i| is the same layer run in fp32 on the absolute values of its operands. Each
// case runs with activations in nchw order and in nhwc (how the autoencoder's blocks hand them
// over in bf16), the nhwc results put back into nchw for the comparison.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hernav/core/rng.hpp"
#include "hernav/nn/conv.hpp"
#include "hernav/nn/precision.hpp"

namespace hernav::nn {
namespace {

constexpr double kRelative = 1.0 / 128;  // 2^-7

struct Case {
  bool transposed;
  int in, out, stride, batch, height, width;
};

// (N, C, H, W) values in nhwc memory order, and back.
Tensor<float> to_nhwc(const Tensor<float>& t) {
  const Shape& s = t.shape();
  Tensor<float> out(s);
  for (int n = 0; n < s[0]; ++n)
    for (int c = 0; c < s[1]; ++c)
      for (int p = 0; p < s[2] * s[3]; ++p)
        out.data()[(static_cast<std::size_t>(n) * s[2] * s[3] + p) * s[1] + c] =
            t.data()[(static_cast<std::size_t>(n) * s[1] + c) * s[2] * s[3] + p];
  return out;
}
Tensor<float> to_nchw(const Tensor<float>& t) {
  const Shape& s = t.shape();
  Tensor<float> out(s);
  for (int n = 0; n < s[0]; ++n)
    for (int c = 0; c < s[1]; ++c)
      for (int p = 0; p < s[2] * s[3]; ++p)
        out.data()[(static_cast<std::size_t>(n) * s[1] + c) * s[2] * s[3] + p] =
            t.data()[(static_cast<std::size_t>(n) * s[2] * s[3] + p) * s[1] + c];
  return out;
}

void fill(std::span<float> v, Rng& rng) {
  for (auto& x : v) x = static_cast<float>(rng.normal());
}

template <template <class> class Layer>
struct Run {
  Params<float> params;
  Layer<float> layer;
  Tensor<float> y, dx;
  std::vector<float> grads;
  Layout layout;
  Run(const Case& c, Precision precision, std::span<const float> weights, Layout order = Layout::nchw)
      : layer(params, "c", c.in, c.out, c.stride), layout(order) {
    std::copy(weights.begin(), weights.end(), params.values().begin());
    layer.set_precision(precision, order, order);
  }
  // x and dy in nchw; y and dx come back in nchw whatever order the layer keeps.
  void go(const Tensor<float>& x, const Tensor<float>& dy) {
    params.zero_grad();
    const bool nhwc = layout == Layout::nhwc;
    const Tensor<float> x_in = nhwc ? to_nhwc(x) : x, dy_in = nhwc ? to_nhwc(dy) : dy;
    y = layer.forward(x_in);
    dx = layer.backward(dy_in);
    if (nhwc) {
      y = to_nchw(y);
      dx = to_nchw(dx);
    }
    grads.assign(params.grads().begin(), params.grads().end());
  }
};

template <template <class> class Layer>
void check(const Case& c, Layout layout) {
  if (!cpu_has_bf16()) GTEST_SKIP() << "this CPU (" << cpu_isa() << ") has no bf16 instructions";
  Rng rng(7);
  Params<float> shape_only;
  Layer<float> probe(shape_only, "c", c.in, c.out, c.stride);
  std::vector<float> weights(shape_only.size());
  fill(weights, rng);
  Tensor<float> x({c.batch, c.in, c.height, c.width});
  fill(std::span<float>(x.data(), x.size()), rng);
  const Shape out = probe.output_shape(x.shape());
  Tensor<float> dy(out);
  fill(std::span<float>(dy.data(), dy.size()), rng);

  Run<Layer> fp32(c, Precision::fp32, weights), bf16(c, Precision::bf16, weights, layout);
  fp32.go(x, dy);
  bf16.go(x, dy);
  // The bounds: the same fp32 layer on |x|, |W| and |dy| (its bias is zero).
  std::vector<float> abs_weights(weights.size());
  std::transform(weights.begin(), weights.end(), abs_weights.begin(), [](float v) { return std::abs(v); });
  Tensor<float> abs_x(x.shape()), abs_dy(dy.shape());
  std::transform(x.data(), x.data() + x.size(), abs_x.data(), [](float v) { return std::abs(v); });
  std::transform(dy.data(), dy.data() + dy.size(), abs_dy.data(), [](float v) { return std::abs(v); });
  Run<Layer> bound(c, Precision::fp32, abs_weights);
  // The bias is registered after the weight: zero it, so the forward bound is Σ|x||w| alone.
  std::fill(bound.params.values().end() - c.out, bound.params.values().end(), 0.0f);
  bound.go(abs_x, abs_dy);

  const auto expect_close = [&](const char* what, const float* got, const float* want, const float* limit,
                                std::size_t n) {
    std::size_t bad = 0, worst = 0;
    double worst_ratio = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double allowed = kRelative * limit[i] + 1e-6;
      const double ratio = std::abs(double(got[i]) - want[i]) / allowed;
      if (ratio > 1) ++bad;
      if (ratio > worst_ratio) worst_ratio = ratio, worst = i;
    }
    EXPECT_EQ(bad, 0u) << what << ": " << bad << " of " << n << " outside the bound; worst at " << worst << ": bf16 "
                       << got[worst] << ", fp32 " << want[worst] << ", bound " << kRelative * limit[worst];
  };
  expect_close("forward", bf16.y.data(), fp32.y.data(), bound.y.data(), fp32.y.size());
  expect_close("dL/dx", bf16.dx.data(), fp32.dx.data(), bound.dx.data(), fp32.dx.size());
  expect_close("dL/dW and dL/db", bf16.grads.data(), fp32.grads.data(), bound.grads.data(), fp32.grads.size());
  // And bf16 is not fp32 by accident: the rounding shows.
  double differ = 0;
  for (std::size_t i = 0; i < fp32.y.size(); ++i) differ += fp32.y.data()[i] != bf16.y.data()[i];
  EXPECT_GT(differ, 0.5 * double(fp32.y.size()));
}

TEST(Bf16, ConvolutionsMatchFp32WithinTheirRounding) {
  for (const Case c : {Case{false, 3, 16, 2, 4, 32, 32}, Case{false, 16, 16, 1, 4, 16, 16},
                       Case{false, 64, 32, 1, 2, 8, 8}, Case{false, 8, 32, 2, 3, 12, 10},
                       Case{false, 8, 16, 2, 2, 7, 7}})
    for (const Layout layout : {Layout::nchw, Layout::nhwc}) {
      SCOPED_TRACE(testing::Message() << "conv " << c.in << "->" << c.out << " stride " << c.stride << " at "
                                      << c.height << "x" << c.width << (layout == Layout::nhwc ? ", nhwc" : ""));
      check<Conv2d>(c, layout);
    }
}

TEST(Bf16, TransposedConvolutionsMatchFp32WithinTheirRounding) {
  for (const Case c : {Case{true, 16, 16, 2, 4, 8, 8}, Case{true, 16, 3, 1, 4, 32, 32},
                       Case{true, 64, 32, 2, 2, 4, 4}, Case{true, 8, 16, 2, 3, 6, 5}})
    for (const Layout layout : {Layout::nchw, Layout::nhwc}) {
      SCOPED_TRACE(testing::Message() << "deconv " << c.in << "->" << c.out << " stride " << c.stride << " at "
                                      << c.height << "x" << c.width << (layout == Layout::nhwc ? ", nhwc" : ""));
      check<ConvTranspose2d>(c, layout);
    }
}

TEST(Bf16, BackwardWithoutItsForwardIsAnError) {
  if (!cpu_has_bf16()) GTEST_SKIP() << "this CPU (" << cpu_isa() << ") has no bf16 instructions";
  Params<float> params;
  Conv2d<float> conv(params, "c", 3, 4, 1);
  conv.set_precision(Precision::bf16);
  Tensor<float> x({2, 3, 8, 8}), dy({2, 4, 8, 8});
  x.zero();
  dy.zero();
  conv.forward(x);
  conv.set_precision(Precision::bf16, Layout::nchw, Layout::nhwc);  // drops the primitives that held x
  EXPECT_THROW(conv.backward(dy), Error);
}

TEST(Bf16, DoubleLayersAndUnresolvedPrecisionsAreRefused) {
  Params<double> params;
  Conv2d<double> conv(params, "c", 3, 4, 1);
  EXPECT_THROW(conv.set_precision(Precision::bf16), Error);
  Params<float> fparams;
  Conv2d<float> fconv(fparams, "c", 3, 4, 1);
  EXPECT_THROW(fconv.set_precision(Precision::automatic), Error);
}

}  // namespace
}  // namespace hernav::nn
