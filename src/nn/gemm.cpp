// GCC 12 reports a false "maybe uninitialized" inside Eigen's AVX-512 GEMM packing (_mm256_undefined_pd);
// the pragma must precede the Eigen headers.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "hernav/nn/gemm.hpp"

#include <omp.h>

#include <Eigen/Core>
#include <algorithm>

namespace hernav::nn {
namespace {

template <class T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using ConstMap = Eigen::Map<const Mat<T>, 0, Eigen::OuterStride<>>;
template <class T>
using MutMap = Eigen::Map<Mat<T>, 0, Eigen::OuterStride<>>;

// C[r0:r1, c0:c1] of the product, serially.
template <class T>
void block(bool ta, bool tb, long r0, long r1, long c0, long c1, long k, T alpha, const T* a, long lda, const T* b,
           long ldb, T beta, T* c, long ldc) {
  if (r1 <= r0 || c1 <= c0) return;
  MutMap<T> out(c + c0 * ldc + r0, r1 - r0, c1 - c0, Eigen::OuterStride<>(ldc));
  // op(A) rows r0..r1: A is m x k (or k x m when transposed).
  const ConstMap<T> A = ta ? ConstMap<T>(a + r0 * lda, k, r1 - r0, Eigen::OuterStride<>(lda))
                           : ConstMap<T>(a + r0, r1 - r0, k, Eigen::OuterStride<>(lda));
  const ConstMap<T> B = tb ? ConstMap<T>(b + c0, c1 - c0, k, Eigen::OuterStride<>(ldb))
                           : ConstMap<T>(b + c0 * ldb, k, c1 - c0, Eigen::OuterStride<>(ldb));
  if (beta == T(0)) out.setZero();
  else if (beta != T(1)) out *= beta;
  if (ta && tb) out.noalias() += alpha * (A.transpose() * B.transpose());
  else if (ta) out.noalias() += alpha * (A.transpose() * B);
  else if (tb) out.noalias() += alpha * (A * B.transpose());
  else out.noalias() += alpha * (A * B);
}

}  // namespace

template <class T>
void gemm(bool ta, bool tb, long m, long n, long k, T alpha, const T* a, long lda, const T* b, long ldb, T beta, T* c,
          long ldc) {
  const double work = static_cast<double>(m) * static_cast<double>(n) * static_cast<double>(k);
  const int threads = omp_in_parallel() || work < 2e5 ? 1 : omp_get_max_threads();
  if (threads == 1) {
    block(ta, tb, 0, m, 0, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
    return;
  }
  const bool by_rows = m >= n;
  const long len = by_rows ? m : n, quantum = by_rows ? 16 : 4;  // keep blocks SIMD-aligned
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const long chunk = ((len + nt - 1) / nt + quantum - 1) / quantum * quantum;
    const long lo = std::min(len, t * chunk), hi = std::min(len, lo + chunk);
    if (by_rows) block(ta, tb, lo, hi, 0L, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
    else block(ta, tb, 0L, m, lo, hi, k, alpha, a, lda, b, ldb, beta, c, ldc);
  }
}

template void gemm(bool, bool, long, long, long, float, const float*, long, const float*, long, float, float*, long);
template void gemm(bool, bool, long, long, long, double, const double*, long, const double*, long, double, double*,
                   long);

}  // namespace hernav::nn
