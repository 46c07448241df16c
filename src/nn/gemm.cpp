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
  // The cut into blocks depends on the product's sizes and the machine's processor count, never
  // on how many threads run the blocks: Eigen's blocking follows each block's shape, so another
  // cut rounds differently, and a run must give the same bits on one thread or two.
  const double work = static_cast<double>(m) * static_cast<double>(n) * static_cast<double>(k);
  const bool by_rows = m >= n;
  const long len = by_rows ? m : n, quantum = by_rows ? 16 : 4;  // keep blocks SIMD-aligned
  const long parts = work < 2e5 ? 1 : std::min<long>(omp_get_num_procs(), (len + quantum - 1) / quantum);
  const long chunk = ((len + parts - 1) / parts + quantum - 1) / quantum * quantum;
  const auto run_part = [&](long part) {
    const long lo = std::min(len, part * chunk), hi = std::min(len, lo + chunk);
    if (by_rows) block(ta, tb, lo, hi, 0L, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
    else block(ta, tb, 0L, m, lo, hi, k, alpha, a, lda, b, ldb, beta, c, ldc);
  };
  const long threads = omp_in_parallel() ? 1 : std::min<long>(parts, omp_get_max_threads());
  if (threads <= 1) {
    for (long part = 0; part < parts; ++part) run_part(part);
    return;
  }
#pragma omp parallel for num_threads(static_cast<int>(threads)) schedule(static)
  for (long part = 0; part < parts; ++part) run_part(part);
}

template void gemm(bool, bool, long, long, long, float, const float*, long, const float*, long, float, float*, long);
template void gemm(bool, bool, long, long, long, double, const double*, long, const double*, long, double, double*,
                   long);

}  // namespace hernav::nn
