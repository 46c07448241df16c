// C = alpha op(A) op(B) + beta C on column-major arrays, split over OpenMP threads in blocks of
// C's columns (or rows, whichever is longer), each block one serial Eigen GEMM. Eigen's own
// threading is off (EIGEN_DONT_PARALLELIZE): its threads spin-wait on each other inside every
// product, which on a shared 2-core machine turns a descheduled thread into a stall per GEMM.
// Inside an OpenMP parallel region (the convolutions' batch loop) this runs serially.
#pragma once

namespace hernav::nn {

template <class T>
void gemm(bool transpose_a, bool transpose_b, long m, long n, long k, T alpha, const T* a, long lda, const T* b,
          long ldb, T beta, T* c, long ldc);

}  // namespace hernav::nn
