// C = alpha op(A) op(B) + beta C on column-major arrays, cut into blocks of C's columns (or rows,
// whichever is longer), one per processor, each block one serial Eigen GEMM run on an OpenMP
// thread. The cut does not depend on the thread count, so neither do the results. Eigen's own
// threading is off (EIGEN_DONT_PARALLELIZE): its threads spin-wait on each other inside every
// product, which on a shared 2-core machine turns a descheduled thread into a stall per GEMM.
// Inside an OpenMP parallel region (the convolutions' batch loop) the blocks run serially.
#pragma once

namespace hernav::nn {

template <class T>
void gemm(bool transpose_a, bool transpose_b, long m, long n, long k, T alpha, const T* a, long lda, const T* b,
          long ldb, T beta, T* c, long ldc);

}  // namespace hernav::nn
