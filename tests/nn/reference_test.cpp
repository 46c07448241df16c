// Forward passes against direct loops written from the definitions (torch's semantics): the
// gradient test only proves backward matches forward, this proves forward computes the right thing.
#include <gtest/gtest.h>

#include <cmath>

#include "hernav/nn/conv.hpp"
#include "hernav/nn/lstm.hpp"
#include "../support/scoped_tiles.hpp"

namespace hernav::nn {
namespace {

Tensor<float> random_tensor(const Shape& shape, Rng& rng) {
  Tensor<float> t(shape);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<float>(rng.normal());
  return t;
}

void randomise(Params<float>& params, Rng& rng) {
  for (float& v : params.values()) v = static_cast<float>(rng.normal());
}

struct ConvShape {
  int n, c, h, w, k, stride;
  long tile_bytes;  // 0: the default; conv.cpp cuts only images of >= 256 small-side pixels into row tiles
};

class ConvReference : public ::testing::TestWithParam<ConvShape> {};

TEST_P(ConvReference, Conv2dMatchesDirectSum) {
  const ConvShape s = GetParam();
  const test::ScopedConvTileBytes tiles(s.tile_bytes);
  Rng rng(1);
  Params<float> params;
  Conv2d<float> conv(params, "c", s.c, s.k, s.stride);
  randomise(params, rng);
  const Tensor<float> x = random_tensor({s.n, s.c, s.h, s.w}, rng);
  const Tensor<float>& y = conv.forward(x);
  const int ho = (s.h - 1) / s.stride + 1, wo = (s.w - 1) / s.stride + 1;
  ASSERT_EQ(y.shape(), (Shape{s.n, s.k, ho, wo}));
  const float* w = params.values().data();
  const float* b = w + static_cast<std::size_t>(s.k) * s.c * 9;
  double worst = 0;
  for (int n = 0; n < s.n; ++n)
    for (int o = 0; o < s.k; ++o)
      for (int i = 0; i < ho; ++i)
        for (int j = 0; j < wo; ++j) {
          double sum = b[o];
          for (int c = 0; c < s.c; ++c)
            for (int ky = 0; ky < 3; ++ky)
              for (int kx = 0; kx < 3; ++kx) {
                const int iy = i * s.stride - 1 + ky, ix = j * s.stride - 1 + kx;
                if (iy < 0 || iy >= s.h || ix < 0 || ix >= s.w) continue;
                sum += double(w[((o * s.c + c) * 3 + ky) * 3 + kx]) * x[((n * s.c + c) * s.h + iy) * s.w + ix];
              }
          worst = std::max(worst, std::abs(sum - y[((n * s.k + o) * ho + i) * wo + j]));
        }
  EXPECT_LT(worst, 1e-4);
}

// torch.nn.ConvTranspose2d(c, k, 3, stride, padding=1, output_padding=stride - 1).
TEST_P(ConvReference, ConvTranspose2dMatchesScatter) {
  const ConvShape s = GetParam();
  const test::ScopedConvTileBytes tiles(s.tile_bytes);
  Rng rng(2);
  Params<float> params;
  ConvTranspose2d<float> conv(params, "c", s.c, s.k, s.stride);
  randomise(params, rng);
  const Tensor<float> x = random_tensor({s.n, s.c, s.h, s.w}, rng);
  const Tensor<float>& y = conv.forward(x);
  const int ho = (s.h - 1) * s.stride - 2 + 3 + (s.stride - 1), wo = (s.w - 1) * s.stride - 2 + 3 + (s.stride - 1);
  ASSERT_EQ(ho, s.h * s.stride);
  ASSERT_EQ(y.shape(), (Shape{s.n, s.k, ho, wo}));
  const float* w = params.values().data();
  const float* b = w + static_cast<std::size_t>(s.k) * s.c * 9;
  std::vector<double> ref(y.size());
  for (int n = 0; n < s.n; ++n)
    for (int o = 0; o < s.k; ++o)
      for (int p = 0; p < ho * wo; ++p) ref[static_cast<std::size_t>((n * s.k + o) * ho * wo + p)] = b[o];
  for (int n = 0; n < s.n; ++n)
    for (int c = 0; c < s.c; ++c)
      for (int i = 0; i < s.h; ++i)
        for (int j = 0; j < s.w; ++j)
          for (int o = 0; o < s.k; ++o)
            for (int ky = 0; ky < 3; ++ky)
              for (int kx = 0; kx < 3; ++kx) {
                const int oy = i * s.stride - 1 + ky, ox = j * s.stride - 1 + kx;
                if (oy < 0 || oy >= ho || ox < 0 || ox >= wo) continue;
                ref[static_cast<std::size_t>(((n * s.k + o) * ho + oy) * wo + ox)] +=
                    double(w[((c * s.k + o) * 3 + ky) * 3 + kx]) * x[((n * s.c + c) * s.h + i) * s.w + j];
              }
  double worst = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) worst = std::max(worst, std::abs(ref[i] - y[i]));
  EXPECT_LT(worst, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ConvReference,
                         ::testing::Values(ConvShape{2, 3, 8, 8, 4, 1, 0}, ConvShape{3, 4, 9, 7, 5, 2, 0},
                                           ConvShape{2, 3, 16, 12, 2, 2, 0},
                                           // Row tiles: 17x16 small sides (272 pixels) in tiles of 2 rows
                                           // (conv: 6000 / (45 taps x 16 x 4 bytes)) or 3 (transposed: 27
                                           // taps), the last shorter; and 17x16 / 34x31 in 1-row tiles.
                                           ConvShape{2, 5, 17, 16, 3, 1, 6000}, ConvShape{2, 2, 34, 31, 3, 2, 300},
                                           ConvShape{9, 3, 4, 5, 4, 2, 0},
                                           ConvShape{8, 4, 3, 3, 2, 1, 0}));

// torch.nn.LSTM's equations, gate order i, f, g, o, one step at a time.
TEST(LstmReference, MatchesTorchEquations) {
  Rng rng(3);
  Params<float> params;
  const int steps = 5, batch = 2, in = 3, hidden = 4;
  Lstm<float> lstm(params, "lstm", in, hidden);
  randomise(params, rng);
  const Tensor<float> x = random_tensor({steps, batch, in}, rng);
  const Tensor<float> h0 = random_tensor({batch, hidden}, rng), c0 = random_tensor({batch, hidden}, rng);
  const Tensor<float>& out = lstm.forward(x, &h0, &c0);
  const float* w_ih = params.values().data();            // (4H, in), column-major
  const float* w_hh = w_ih + 4 * hidden * in;            // (4H, H)
  const float* bias = w_hh + 4 * hidden * hidden;
  auto sigmoid = [](double v) { return 1.0 / (1.0 + std::exp(-v)); };
  for (int b = 0; b < batch; ++b) {
    std::vector<double> h(h0.data() + b * hidden, h0.data() + (b + 1) * hidden);
    std::vector<double> c(c0.data() + b * hidden, c0.data() + (b + 1) * hidden);
    for (int t = 0; t < steps; ++t) {
      std::vector<double> g(4 * hidden);
      for (int r = 0; r < 4 * hidden; ++r) {
        g[r] = bias[r];
        for (int i = 0; i < in; ++i) g[r] += w_ih[i * 4 * hidden + r] * x[(t * batch + b) * in + i];
        for (int j = 0; j < hidden; ++j) g[r] += w_hh[j * 4 * hidden + r] * h[j];
      }
      for (int j = 0; j < hidden; ++j) {
        c[j] = sigmoid(g[hidden + j]) * c[j] + sigmoid(g[j]) * std::tanh(g[2 * hidden + j]);
        h[j] = sigmoid(g[3 * hidden + j]) * std::tanh(c[j]);
        EXPECT_NEAR(out[(t * batch + b) * hidden + j], h[j], 1e-5) << "t " << t << " b " << b << " j " << j;
      }
    }
    for (int j = 0; j < hidden; ++j) EXPECT_NEAR(lstm.final_c()[b * hidden + j], c[j], 1e-5);
  }
}

// Acting runs the LSTM one step at a time, carrying final_h / final_c: it must equal one pass.
TEST(LstmReference, StepByStepEqualsOneSequence) {
  Rng rng(4);
  Params<float> params;
  const int steps = 6, batch = 3, in = 5, hidden = 7;
  Lstm<float> lstm(params, "lstm", in, hidden);
  lstm.init(rng);
  const Tensor<float> x = random_tensor({steps, batch, in}, rng);
  const Tensor<float> whole = lstm.forward(x);
  Tensor<float> h({batch, hidden}), c({batch, hidden}), xt({1, batch, in});
  h.zero(), c.zero();
  for (int t = 0; t < steps; ++t) {
    std::copy_n(x.data() + t * batch * in, batch * in, xt.data());
    const Tensor<float>& out = lstm.forward(xt, &h, &c);
    for (int i = 0; i < batch * hidden; ++i) EXPECT_NEAR(out[i], whole[t * batch * hidden + i], 1e-6);
    h = lstm.final_h();
    c = lstm.final_c();
  }
}

}  // namespace
}  // namespace hernav::nn
