// The leading right singular vectors of a matrix read a block of rows at a time (one too large
// to hold: a dataset of frames, each a row), by a randomised range finder with power iterations
// (Halko, Martinsson & Tropp 2011, algorithms 4.4 and 5.1): Y = X Ω for a Gaussian Ω of
// rank + oversampling columns, orthonormalised, then refined by `power_iterations` passes
// through X^T and X; the SVD of the small projection gives the vectors. Each pass reads X once,
// so the cost is (2 + 2 power_iterations) products of X with a thin matrix.
//
// Seeded and reproducible: the same bits for a seed on one thread or several (the products go
// through nn::gemm, whose cut into blocks does not depend on the thread count, and the blocks of
// rows are summed in order).
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <functional>

namespace hernav::nn {

// A matrix of `rows` x `cols` given a block of rows at a time.
struct RowBlocks {
  long rows = 0;
  long cols = 0;
  long block = 1024;  // rows per call of read
  // Writes rows [begin, end) into `out`: (end - begin) rows of `cols` floats, one after another.
  std::function<void(long begin, long end, float* out)> read;
};

struct TruncatedSvd {
  Eigen::MatrixXf vectors;  // cols x rank: the leading right singular vectors, orthonormal columns
  Eigen::VectorXf values;   // their singular values, descending
};

// The `rank` leading right singular vectors of x (rank + oversampling must not exceed min(rows,
// cols)). Each vector's sign makes its largest entry in magnitude positive.
TruncatedSvd randomized_svd(const RowBlocks& x, int rank, std::uint64_t seed, int oversampling = 10,
                            int power_iterations = 2);

}  // namespace hernav::nn
