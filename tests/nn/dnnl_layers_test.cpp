// The layers on oneDNN, in bf16 and in fp32, against the fp32 ones on Eigen on random inputs,
// forward and backward, for every layer kind, stride and epilogue the autoencoders use, and a
// whole residual block.
//
// bf16's tolerance, from its 8-bit mantissa: rounding a value to bf16 changes it by at most
// u = 2^-9 of its size, so a product of two rounded operands is off by at most (2u + u²)|a||b|,
// and a sum of such products, accumulated in fp32 (2^-24 per addition, negligible here), by at
// most 2u Σ|a_i||b_i|. A bf16 output is rounded once more, by at most u|y|. Each element is
// therefore checked against
//   |y_bf16 - y_fp32| <= 2^-7 Σ|a_i||b_i| + 2^-8 |y_fp32| + 1e-6      (2x slack on each term)
// where Σ|a_i||b_i| is the same layer run in fp32 on the absolute values of its operands; the
// weight and bias gradients stay fp32 and have no second term. A LeakyReLU does not widen an
// error (its slope is at most 1); a residual sum adds the skip exactly before the last rounding.
//
// fp32 on oneDNN computes the same sums as Eigen in another order, so they differ only by fp32's
// roundings (2^-24 per addition): in sums of up to a few thousand terms (the weight gradients
// sum over the batch's pixels) random rounding errors grow as about √n 2^-24 Σ|a_i||b_i|, at most
// 2^-18 here, and the bound 2^-14 Σ|a_i||b_i| + 2^-22 |y| + 1e-6 leaves 16x of slack; one product
// missed or misplaced in a 3x3 window (a padding or stride mistake) is of order Σ/(9 C) > 2^-10 Σ.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>

#include "hernav/core/rng.hpp"
#include "hernav/nn/conv.hpp"
#include "hernav/nn/nhwc.hpp"
#include "hernav/nn/precision.hpp"
#include "hernav/nn/residual_block.hpp"

namespace hernav::nn {
namespace {

// The per-element bound's terms: a share of Σ|a_i||b_i|, and one of |y| for a rounded output.
template <class A>
struct Bound;
template <>
struct Bound<bfloat16> {
  static constexpr double products = 1.0 / 128, output = 1.0 / 256;  // 2^-7, 2^-8
};
template <>
struct Bound<float> {
  static constexpr double products = 1.0 / 16384, output = 1.0 / 4194304;  // 2^-14, 2^-22
};
constexpr float kSlope = 0.01f;

struct LayerCase {
  int in, out, stride, batch, height, width;
};
enum class Fused { none, leaky, skip };

// Random values that bf16 holds exactly, so both paths see the same operands.
Tensor<float> random_bf16_values(const Shape& s, Rng& rng) {
  Tensor<float> t(s);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<float>(bfloat16(static_cast<float>(rng.normal())));
  return t;
}

Tensor<float> absolute(const Tensor<float>& t) {
  Tensor<float> out(t.shape());
  std::transform(t.data(), t.data() + t.size(), out.data(), [](float v) { return std::abs(v); });
  return out;
}

// What the layers give for one input and output gradient: all fp32, in NCHW order.
struct Result {
  Tensor<float> y, dx;
  std::vector<float> grads;
};

template <template <class> class Layer>
Result run_fp32(const LayerCase& c, std::span<const float> weights, const Tensor<float>& x, const Tensor<float>& dz,
                Fused fused, const Tensor<float>& skip) {
  Params<float> params;
  Layer<float> layer(params, "c", c.in, c.out, c.stride);
  std::copy(weights.begin(), weights.end(), params.values().begin());
  params.zero_grad();
  Result r;
  r.y = layer.forward(x);
  for (std::size_t i = 0; i < r.y.size(); ++i) {
    if (fused == Fused::leaky && r.y[i] < 0) r.y[i] *= kSlope;
    if (fused == Fused::skip) r.y[i] += skip[i];
  }
  r.dx = layer.backward(dz);
  r.grads.assign(params.grads().begin(), params.grads().end());
  return r;
}

template <class A, template <class> class Layer>
Result run_dnnl(const LayerCase& c, std::span<const float> weights, const Tensor<float>& x, const Tensor<float>& dz,
                Fused fused, const Tensor<float>& skip) {
  Params<float> params;
  Layer<float> layer(params, "c", c.in, c.out, c.stride);
  std::copy(weights.begin(), weights.end(), params.values().begin());
  params.zero_grad();
  Nhwc<A> x_a, dz_a, skip_a;
  to_nhwc(x, x_a);
  to_nhwc(dz, dz_a);
  Epilogue<A> epilogue;
  if (fused == Fused::leaky) epilogue.leaky_slope = kSlope;
  if (fused == Fused::skip) {
    to_nhwc(skip, skip_a);
    epilogue.skip = &skip_a;
  }
  Result r;
  to_nchw(layer.forward(x_a, epilogue), r.y);
  Nhwc<A> dx_a;
  layer.backward(dz_a, dx_a);
  to_nchw(dx_a, r.dx);
  r.grads.assign(params.grads().begin(), params.grads().end());
  return r;
}

template <class A>
void expect_within(const char* what, const float* got, const float* want, const float* products, bool rounded,
                   std::size_t n) {
  std::size_t bad = 0, worst = 0;
  double worst_ratio = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double allowed =
        Bound<A>::products * products[i] + (rounded ? Bound<A>::output * std::abs(want[i]) : 0.0) + 1e-6;
    const double ratio = std::abs(double(got[i]) - want[i]) / allowed;
    if (ratio > 1) ++bad;
    if (ratio > worst_ratio) worst_ratio = ratio, worst = i;
  }
  EXPECT_EQ(bad, 0u) << what << ": " << bad << " of " << n << " outside the bound; worst at " << worst
                     << ": oneDNN " << got[worst] << ", Eigen fp32 " << want[worst] << " (" << worst_ratio
                     << " x the bound)";
}

// bf16 needs bf16 instructions; oneDNN's fp32 runs on every CPU.
template <class A>
bool cpu_runs() {
  return !std::is_same_v<A, bfloat16> || cpu_has_bf16();
}

template <class A, template <class> class Layer>
void check(const LayerCase& c, Fused fused) {
  if (!cpu_runs<A>()) GTEST_SKIP() << "this CPU (" << cpu_isa() << ") has no bf16 instructions";
  Rng rng(7);
  Params<float> shape_only;
  Layer<float> probe(shape_only, "c", c.in, c.out, c.stride);
  std::vector<float> weights(shape_only.size());
  for (auto& w : weights) w = static_cast<float>(rng.normal());
  const Tensor<float> x = random_bf16_values({c.batch, c.in, c.height, c.width}, rng);
  const Shape out = probe.output_shape(x.shape());
  const Tensor<float> dz = random_bf16_values(out, rng), skip = random_bf16_values(out, rng);

  const Result fp32 = run_fp32<Layer>(c, weights, x, dz, fused, skip);
  const Result dnnl = run_dnnl<A, Layer>(c, weights, x, dz, fused, skip);
  // The products' sizes: the fp32 layer on |x|, |W| and |dz| with a zero bias (registered last).
  std::vector<float> abs_weights(weights.size());
  std::transform(weights.begin(), weights.end(), abs_weights.begin(), [](float v) { return std::abs(v); });
  std::fill(abs_weights.end() - c.out, abs_weights.end(), 0.0f);
  const Result sizes = run_fp32<Layer>(c, abs_weights, absolute(x), absolute(dz), Fused::none, skip);

  expect_within<A>("forward", dnnl.y.data(), fp32.y.data(), sizes.y.data(), true, fp32.y.size());
  expect_within<A>("dL/dx", dnnl.dx.data(), fp32.dx.data(), sizes.dx.data(), true, fp32.dx.size());
  expect_within<A>("dL/dW and dL/db", dnnl.grads.data(), fp32.grads.data(), sizes.grads.data(), false,
                   fp32.grads.size());
  // And bf16 is not fp32 by accident: the rounding shows.
  if constexpr (std::is_same_v<A, bfloat16>) {
    double differ = 0;
    for (std::size_t i = 0; i < fp32.y.size(); ++i) differ += fp32.y[i] != dnnl.y[i];
    EXPECT_GT(differ, 0.5 * double(fp32.y.size()));
  }
}

const char* name(Fused f) { return f == Fused::none ? "" : f == Fused::leaky ? ", LeakyReLU" : ", + skip"; }

template <class A>
void check_convolutions() {
  for (const LayerCase c : {LayerCase{3, 16, 2, 4, 32, 32}, LayerCase{16, 16, 1, 4, 16, 16}, LayerCase{64, 32, 1, 2, 8, 8},
                       LayerCase{8, 32, 2, 3, 12, 10}, LayerCase{8, 16, 2, 2, 7, 7}})
    for (const Fused fused : {Fused::none, Fused::leaky, Fused::skip}) {
      SCOPED_TRACE(testing::Message() << "conv " << c.in << "->" << c.out << " stride " << c.stride << " at "
                                      << c.height << "x" << c.width << name(fused));
      check<A, Conv2d>(c, fused);
    }
}

template <class A>
void check_transposed_convolutions() {
  for (const LayerCase c : {LayerCase{16, 16, 2, 4, 8, 8}, LayerCase{16, 3, 1, 4, 32, 32}, LayerCase{64, 32, 2, 2, 4, 4},
                       LayerCase{8, 16, 2, 3, 6, 5}})
    for (const Fused fused : {Fused::none, Fused::leaky, Fused::skip}) {
      SCOPED_TRACE(testing::Message() << "deconv " << c.in << "->" << c.out << " stride " << c.stride << " at "
                                      << c.height << "x" << c.width << name(fused));
      check<A, ConvTranspose2d>(c, fused);
    }
}

TEST(Bf16, ConvolutionsMatchFp32WithinTheirRounding) { check_convolutions<bfloat16>(); }
TEST(Bf16, TransposedConvolutionsMatchFp32WithinTheirRounding) { check_transposed_convolutions<bfloat16>(); }
TEST(OnednnFp32, ConvolutionsMatchEigenWithinFp32Rounding) { check_convolutions<float>(); }
TEST(OnednnFp32, TransposedConvolutionsMatchEigenWithinFp32Rounding) { check_transposed_convolutions<float>(); }

// A whole block, where the LeakyReLUs' derivatives and the skip's gradient are applied between
// the layers by separate oneDNN passes. Element by element no tight bound holds: where rounding
// moves a pre-activation near zero across it, the derivative there changes from 1 to the slope.
// Such elements are few, so the results are checked in norm: in bf16 the forward within 1 % of
// Eigen's fp32 (0.4 % measured), the gradients within 6 % (up to 3.8 % measured); in fp32 within
// 10^-5 and 10^-4. A wrong sign or a missing skip term is of order 100 %.
template <class A, template <class> class Layer>
void check_block(int in, int out, int stride) {
  if (!cpu_runs<A>()) GTEST_SKIP() << "this CPU (" << cpu_isa() << ") has no bf16 instructions";
  const bool bf16 = std::is_same_v<A, bfloat16>;
  const double forward_tolerance = bf16 ? 0.01 : 1e-5, gradient_tolerance = bf16 ? 0.06 : 1e-4;
  Rng rng(11);
  Params<float> params;
  ResidualBlock<float, Layer> block(params, "b", in, out, stride);
  block.init(rng);
  const Tensor<float> x = random_bf16_values({3, in, 12, 12}, rng);
  const Tensor<float> dy = random_bf16_values(block.output_shape(x.shape()), rng);
  params.zero_grad();
  const Tensor<float> y32 = block.forward(x);
  const Tensor<float> dx32 = block.backward(dy);
  const std::vector<float> grads32(params.grads().begin(), params.grads().end());
  params.zero_grad();
  Nhwc<A> x_a, dy_a;
  to_nhwc(x, x_a);
  to_nhwc(dy, dy_a);
  Tensor<float> y_dnnl, dx_dnnl;
  to_nchw(block.forward(x_a), y_dnnl);
  GradientBuffers<A> buffers;
  to_nchw(block.backward(dy_a, buffers), dx_dnnl);
  const auto relative_error = [](const float* got, const float* want, std::size_t n) {
    double error = 0, size = 0;
    for (std::size_t i = 0; i < n; ++i) {
      error += (double(got[i]) - want[i]) * (double(got[i]) - want[i]);
      size += double(want[i]) * want[i];
    }
    return std::sqrt(error / size);
  };
  EXPECT_LT(relative_error(y_dnnl.data(), y32.data(), y32.size()), forward_tolerance);
  EXPECT_LT(relative_error(dx_dnnl.data(), dx32.data(), dx32.size()), gradient_tolerance);
  EXPECT_LT(relative_error(params.grads().data(), grads32.data(), grads32.size()), gradient_tolerance);
}

template <class A>
void check_blocks() {
  check_block<A, Conv2d>(8, 16, 2);
  check_block<A, Conv2d>(16, 16, 1);
  check_block<A, ConvTranspose2d>(16, 8, 2);
  check_block<A, ConvTranspose2d>(16, 3, 1);
}

TEST(Bf16, ResidualBlocksMatchFp32) { check_blocks<bfloat16>(); }
TEST(OnednnFp32, ResidualBlocksMatchEigen) { check_blocks<float>(); }

TEST(Bf16, BackwardWithoutAForwardIsAnError) {
  if (!cpu_has_bf16()) GTEST_SKIP() << "this CPU (" << cpu_isa() << ") has no bf16 instructions";
  Params<float> params;
  Conv2d<float> conv(params, "c", 3, 4, 1);
  Nhwc<bfloat16> dz({2, 4, 8, 8}), dx;
  EXPECT_THROW(conv.backward(dz, dx), Error);
}

TEST(OnednnFp32, BackwardWithoutAForwardIsAnError) {
  Params<float> params;
  ConvTranspose2d<float> conv(params, "c", 3, 4, 2);
  Nhwc<float> dz({2, 4, 16, 16}), dx;
  EXPECT_THROW(conv.backward(dz, dx), Error);
}

TEST(Bf16, DoubleLayersAreRefused) {
  Params<double> params;
  Conv2d<double> conv(params, "c", 3, 4, 1);
  EXPECT_THROW(conv.forward(Nhwc<bfloat16>({1, 3, 8, 8})), Error);
  EXPECT_THROW(conv.forward(Nhwc<float>({1, 3, 8, 8})), Error);
}

}  // namespace
}  // namespace hernav::nn
