// The threaded GEMM splits C into SIMD-aligned blocks of rows or columns: every block, with each
// transpose, alpha, beta and padded leading dimensions, must land where a plain triple loop puts it.
#include "hernav/nn/gemm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "../support/scoped_threads.hpp"

namespace hernav::nn {
namespace {

struct GemmCase {
  long m, n, k;
};

// op(A)(i, p) of a column-major array with leading dimension ld.
float at(const std::vector<float>& x, bool transposed, long ld, long i, long p) {
  return transposed ? x[static_cast<std::size_t>(i * ld + p)] : x[static_cast<std::size_t>(p * ld + i)];
}

void expect_matches_triple_loop(const GemmCase& c, bool ta, bool tb, int threads) {
  std::mt19937 rng(static_cast<unsigned>(c.m * 131 + c.n * 7 + c.k + (ta ? 1 : 0) + (tb ? 2 : 0)));
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const long pad = 3;
  const long lda = (ta ? c.k : c.m) + pad, ldb = (tb ? c.n : c.k) + pad, ldc = c.m + pad;
  std::vector<float> a(static_cast<std::size_t>(lda * (ta ? c.m : c.k)));
  std::vector<float> b(static_cast<std::size_t>(ldb * (tb ? c.k : c.n)));
  std::vector<float> out(static_cast<std::size_t>(ldc * c.n));
  for (auto* v : {&a, &b, &out})
    for (float& x : *v) x = u(rng);
  const std::vector<float> before = out;
  const float alpha = 0.5f, beta = 0.25f;

  {
    const test::ScopedThreads scoped(threads);
    gemm(ta, tb, c.m, c.n, c.k, alpha, a.data(), lda, b.data(), ldb, beta, out.data(), ldc);
  }

  for (long j = 0; j < c.n; ++j)
    for (long i = 0; i < ldc; ++i) {
      const std::size_t idx = static_cast<std::size_t>(j * ldc + i);
      if (i >= c.m) {  // the padding rows are not C's and stay as they were
        ASSERT_EQ(out[idx], before[idx]) << "padding at (" << i << ", " << j << ")";
        continue;
      }
      double want = beta * static_cast<double>(before[idx]);
      for (long p = 0; p < c.k; ++p)
        want += alpha * static_cast<double>(at(a, ta, lda, i, p)) * at(b, !tb, ldb, j, p);
      ASSERT_NEAR(out[idx], want, 1e-4 * (1.0 + std::abs(want)))
          << "C(" << i << ", " << j << ") of " << c.m << "x" << c.n << "x" << c.k << " ta " << ta << " tb " << tb
          << " threads " << threads;
    }
}

TEST(Gemm, ThreadedBlocksMatchATripleLoopWithEveryTranspose) {
  // Large enough to be split (m n k >= 2e5): taller than wide (split by rows), wider than tall
  // (by columns), and lengths that leave a short last block.
  for (const GemmCase c : {GemmCase{101, 37, 70}, GemmCase{21, 150, 90}, GemmCase{64, 64, 64}})
    for (const bool ta : {false, true})
      for (const bool tb : {false, true})
        for (const int threads : {1, 2, 3}) expect_matches_triple_loop(c, ta, tb, threads);
}

}  // namespace
}  // namespace hernav::nn
