// The bf16 products of the dense and LSTM layers (nn/gemm_bf16.hpp) against fp32.
//
// gemm_bf16 and Bf16Product get operands already rounded to bf16, so against a double-precision
// triple loop over the same rounded values only fp32 accumulation differs: at most k 2^-24 of
// Σ|a||b| (checked with 2^-16, as oneDNN may sum in any order). The layers round their own
// operands: their outputs are held to the layer bound of tests/nn/bf16_test.cpp,
// 2^-7 Σ|a||b| + 1e-6 (fp32 outputs, no second rounding).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/nn/dense.hpp"
#include "hernav/nn/gemm_bf16.hpp"
#include "hernav/nn/lstm.hpp"
#include "hernav/nn/precision.hpp"
#include "../support/scoped_threads.hpp"

namespace hernav::nn {
namespace {

#define SKIP_WITHOUT_BF16() \
  if (!cpu_has_bf16()) GTEST_SKIP() << "this CPU (" << cpu_isa() << ") has no bf16 instructions"

using Bf16Vector = std::vector<bfloat16>;

Bf16Vector random_bf16(std::size_t n, std::mt19937& rng) {
  std::normal_distribution<float> normal;
  Bf16Vector v(n);
  for (auto& x : v) x = bfloat16(normal(rng));
  return v;
}

double value(const Bf16Vector& x, bool transposed, long ld, long i, long p) {
  const long at = transposed ? i * ld + p : p * ld + i;
  return static_cast<double>(x[static_cast<std::size_t>(at)]);
}

// C (m x n, leading dimension ldc) = op(A) op(B) + beta C_before in double, and Σ|a||b|.
void reference(bool ta, bool tb, long m, long n, long k, const Bf16Vector& a, long lda, const Bf16Vector& b, long ldb,
               float beta, const std::vector<float>& before, long ldc, std::vector<double>& c,
               std::vector<double>& sizes) {
  c.assign(before.size(), 0.0), sizes.assign(before.size(), 0.0);
  for (long j = 0; j < n; ++j)
    for (long i = 0; i < m; ++i) {
      double sum = beta * before[static_cast<std::size_t>(j * ldc + i)], size = 0;
      for (long p = 0; p < k; ++p) {
        const double product = value(a, ta, lda, i, p) * value(b, tb, ldb, p, j);
        sum += product, size += std::abs(product);
      }
      c[static_cast<std::size_t>(j * ldc + i)] = sum, sizes[static_cast<std::size_t>(j * ldc + i)] = size;
    }
}

TEST(Bf16Products, GemmMatchesATripleLoopOnTheRoundedOperands) {
  SKIP_WITHOUT_BF16();
  std::mt19937 rng(3);
  for (const bool ta : {false, true})
    for (const bool tb : {false, true})
      for (const float beta : {0.0f, 1.0f}) {
        SCOPED_TRACE(testing::Message() << "ta " << ta << " tb " << tb << " beta " << beta);
        const long m = 37, n = 21, k = 45, pad = 3;
        const long lda = (ta ? k : m) + pad, ldb = (tb ? n : k) + pad, ldc = m + pad;
        const Bf16Vector a = random_bf16(static_cast<std::size_t>(lda * (ta ? m : k)), rng);
        const Bf16Vector b = random_bf16(static_cast<std::size_t>(ldb * (tb ? k : n)), rng);
        std::vector<float> c(static_cast<std::size_t>(ldc * n), 0.5f);
        const std::vector<float> before = c;
        gemm_bf16(ta, tb, m, n, k, a.data(), lda, b.data(), ldb, beta, c.data(), ldc);
        std::vector<double> want, sizes;
        reference(ta, tb, m, n, k, a, lda, b, ldb, beta, before, ldc, want, sizes);
        for (long j = 0; j < n; ++j)
          for (long i = 0; i < m; ++i) {
            const auto at = static_cast<std::size_t>(j * ldc + i);
            ASSERT_NEAR(c[at], want[at], sizes[at] / 65536 + 1e-6) << "at (" << i << ", " << j << ")";
          }
        for (long j = 0; j < n; ++j)  // the padding rows of C untouched
          for (long i = m; i < ldc; ++i) ASSERT_EQ(c[static_cast<std::size_t>(j * ldc + i)], before[0]);
      }
}

TEST(Bf16Products, PackedProductsMatchGemm) {
  SKIP_WITHOUT_BF16();
  std::mt19937 rng(4);
  std::normal_distribution<float> normal;
  for (const bool ta : {false, true})
    for (const float beta : {0.0f, 1.0f}) {
      SCOPED_TRACE(testing::Message() << "ta " << ta << " beta " << beta);
      const long m = 64, n = 9, k = 40;
      std::vector<float> a(static_cast<std::size_t>(m * k));
      for (auto& x : a) x = normal(rng);
      Bf16Vector a16(a.size());
      round_to_bf16(a.data(), a16.data(), a.size());
      const Bf16Vector b = random_bf16(static_cast<std::size_t>(k * n), rng);
      std::vector<float> packed(static_cast<std::size_t>(m * n), 0.25f), plain = packed;
      Bf16Product product(ta, m, n, k, beta);
      product.pack(a.data());
      product.run(b.data(), packed.data());
      gemm_bf16(ta, false, m, n, k, a16.data(), ta ? k : m, b.data(), k, beta, plain.data(), m);
      for (std::size_t i = 0; i < plain.size(); ++i) ASSERT_NEAR(packed[i], plain[i], 1e-4f * (1 + std::abs(plain[i])));
    }
}

// The dense layer: Σ|a||b| of each output, input gradient and weight gradient from the same
// layer in fp32 on absolute values (and a zero bias).
TEST(Bf16Products, DenseLayersMatchFp32WithinTheirRounding) {
  SKIP_WITHOUT_BF16();
  Rng rng(5);
  const int in = 70, out = 33, rows = 12;
  Tensor<float> x({rows, in}), dy({rows, out});
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.normal());
  for (std::size_t i = 0; i < dy.size(); ++i) dy[i] = static_cast<float>(rng.normal());
  struct Run {
    Tensor<float> y, dx;
    std::vector<float> grads;
  };
  const auto run = [&](Precision precision, bool absolute) {
    Params<float> params;
    Dense<float> layer(params, "d", in, out);
    Rng init(9);
    layer.init(init);
    std::fill(params.values().end() - out, params.values().end(), 0.5f);  // a bias, to see it added
    if (absolute) {
      for (float& v : params.values()) v = std::abs(v);
      std::fill(params.values().end() - out, params.values().end(), 0.0f);
    }
    layer.set_precision(precision);
    params.zero_grad();
    Tensor<float> xs = x, dys = dy;
    if (absolute) xs.array() = xs.array().abs(), dys.array() = dys.array().abs();
    Run r;
    r.y = layer.forward(xs);
    r.dx = layer.backward(dys);
    r.grads.assign(params.grads().begin(), params.grads().end());
    return r;
  };
  const Run fp32 = run(Precision::fp32, false), bf16 = run(Precision::bf16, false), sizes = run(Precision::fp32, true);
  const auto expect_within = [](const char* what, const float* got, const float* want, const float* size,
                                std::size_t n) {
    std::size_t bad = 0, differ = 0;
    for (std::size_t i = 0; i < n; ++i) {
      bad += std::abs(double(got[i]) - want[i]) > size[i] / 128 + 1e-6;
      differ += got[i] != want[i];
    }
    EXPECT_EQ(bad, 0u) << what;
    EXPECT_GT(differ, n / 2) << what << ": bf16 is not fp32 by accident";
  };
  expect_within("forward", bf16.y.data(), fp32.y.data(), sizes.y.data(), fp32.y.size());
  expect_within("dL/dx", bf16.dx.data(), fp32.dx.data(), sizes.dx.data(), fp32.dx.size());
  expect_within("dL/dW", bf16.grads.data(), fp32.grads.data(), sizes.grads.data(), fp32.grads.size() - out);
  for (int c = 0; c < out; ++c)  // the bias gradient is a sum of fp32 values in both
    EXPECT_NEAR(bf16.grads[fp32.grads.size() - out + c], fp32.grads[fp32.grads.size() - out + c], 1e-4);
}

// The LSTM's gates and states stay fp32 and only its products round, but through the
// nonlinearities and the recurrence no element-wise bound is tight: checked in norm, within 1 %
// of fp32 over 6 steps (about 0.3 % measured; a wrong transpose or state is of order 100 %).
TEST(Bf16Products, LstmFollowsFp32) {
  SKIP_WITHOUT_BF16();
  const int steps = 6, batch = 5, in = 19, hidden = 16;
  Rng rng(6);
  Tensor<float> x({steps, batch, in}), dh({steps, batch, hidden}), h0({batch, hidden}), c0({batch, hidden});
  for (Tensor<float>* t : {&x, &dh, &h0, &c0})
    for (std::size_t i = 0; i < t->size(); ++i) (*t)[i] = static_cast<float>(rng.normal() * 0.5);
  struct Run {
    Tensor<float> h, dx, dh0, dc0;
    std::vector<float> grads;
  };
  const auto run = [&](Precision precision) {
    Params<float> params;
    Lstm<float> lstm(params, "l", in, hidden);
    Rng init(8);
    lstm.init(init);
    lstm.set_precision(precision);
    params.zero_grad();
    Run r;
    r.h = lstm.forward(x, &h0, &c0);
    r.dx = lstm.backward(dh, steps - 1);  // the last step without a gradient, as in an update
    r.dh0 = lstm.grad_h0(), r.dc0 = lstm.grad_c0();
    r.grads.assign(params.grads().begin(), params.grads().end());
    return r;
  };
  const Run fp32 = run(Precision::fp32), bf16 = run(Precision::bf16);
  const auto relative = [](const float* got, const float* want, std::size_t n) {
    double error = 0, size = 0;
    for (std::size_t i = 0; i < n; ++i) {
      error += std::pow(double(got[i]) - want[i], 2);
      size += double(want[i]) * want[i];
    }
    return std::sqrt(error / size);
  };
  EXPECT_LT(relative(bf16.h.data(), fp32.h.data(), fp32.h.size()), 0.01);
  EXPECT_GT(relative(bf16.h.data(), fp32.h.data(), fp32.h.size()), 0.0);
  EXPECT_LT(relative(bf16.dx.data(), fp32.dx.data(), fp32.dx.size()), 0.01);
  EXPECT_LT(relative(bf16.dh0.data(), fp32.dh0.data(), fp32.dh0.size()), 0.01);
  EXPECT_LT(relative(bf16.dc0.data(), fp32.dc0.data(), fp32.dc0.size()), 0.01);
  EXPECT_LT(relative(bf16.grads.data(), fp32.grads.data(), fp32.grads.size()), 0.01);
}

// oneDNN's matmuls split their work by the thread count they are made with; on these shapes the
// split never cuts the sum over k, so one thread and two give the same bits.
TEST(Bf16Products, SameBitsOnOneThreadOrTwo) {
  SKIP_WITHOUT_BF16();
  std::mt19937 rng(7);
  const long m = 1024, n = 288, k = 519;
  const Bf16Vector a = random_bf16(static_cast<std::size_t>(m * k), rng);
  const Bf16Vector b = random_bf16(static_cast<std::size_t>(k * n), rng);
  std::vector<float> one(static_cast<std::size_t>(m * n)), two(one.size());
  {
    const test::ScopedThreads scoped(1);
    gemm_bf16(false, false, m, n, k, a.data(), m, b.data(), k, 0.0f, one.data(), m);
  }
  {
    const test::ScopedThreads scoped(2);
    gemm_bf16(false, false, m, n, k, a.data(), m, b.data(), k, 0.0f, two.data(), m);
  }
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace hernav::nn
