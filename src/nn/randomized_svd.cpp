#include "hernav/nn/randomized_svd.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <vector>

#include "hernav/core/error.hpp"
#include "hernav/core/rng.hpp"
#include "hernav/nn/gemm.hpp"

namespace hernav::nn {
namespace {

using Matrix = Eigen::MatrixXf;

// An orthonormal basis of a's columns (a thin Q of its QR decomposition).
Matrix orthonormal(const Matrix& a) {
  const Eigen::HouseholderQR<Matrix> qr(a);
  return qr.householderQ() * Matrix::Identity(a.rows(), a.cols());
}

// Calls f(begin, end, block) for each block of x's rows in order; block holds them as a
// cols x (end - begin) column-major matrix (a row of x is a column of it).
template <class F>
void for_each_block(const RowBlocks& x, std::vector<float>& buffer, F&& f) {
  for (long begin = 0; begin < x.rows; begin += x.block) {
    const long end = std::min(x.rows, begin + x.block);
    buffer.resize(static_cast<std::size_t>((end - begin) * x.cols));
    x.read(begin, end, buffer.data());
    f(begin, end, buffer.data());
  }
}

// X b: rows x l, for b of cols x l.
Matrix times(const RowBlocks& x, const Matrix& b, std::vector<float>& buffer) {
  Matrix y(x.rows, b.cols());
  for_each_block(x, buffer, [&](long begin, long end, const float* block) {
    gemm<float>(true, false, end - begin, b.cols(), x.cols, 1.0f, block, x.cols, b.data(), b.rows(), 0.0f,
                y.data() + begin, y.rows());
  });
  return y;
}

// X^T q: cols x l, for q of rows x l, summed over the blocks in their order.
Matrix transposed_times(const RowBlocks& x, const Matrix& q, std::vector<float>& buffer) {
  Matrix z = Matrix::Zero(x.cols, q.cols());
  for_each_block(x, buffer, [&](long begin, long end, const float* block) {
    gemm<float>(false, false, x.cols, q.cols(), end - begin, 1.0f, block, x.cols, q.data() + begin, q.rows(), 1.0f,
                z.data(), z.rows());
  });
  return z;
}

}  // namespace

TruncatedSvd randomized_svd(const RowBlocks& x, int rank, std::uint64_t seed, int oversampling, int power_iterations) {
  const long l = static_cast<long>(rank) + oversampling;
  if (rank < 1 || oversampling < 0 || power_iterations < 0)
    fail("randomized_svd: rank ", rank, ", oversampling ", oversampling, ", power iterations ", power_iterations);
  if (l > std::min(x.rows, x.cols))
    fail("randomized_svd: rank ", rank, " + oversampling ", oversampling, " exceeds the matrix's ", x.rows, " x ",
         x.cols);
  if (x.block < 1 || !x.read) fail("randomized_svd: no rows to read");
  Rng rng(seed);
  Matrix omega(x.cols, l);
  for (long j = 0; j < omega.cols(); ++j)
    for (long i = 0; i < omega.rows(); ++i) omega(i, j) = static_cast<float>(rng.normal());
  std::vector<float> buffer;
  Matrix q = orthonormal(times(x, omega, buffer));
  for (int p = 0; p < power_iterations; ++p) {
    // Orthonormalised between the passes, so the small singular values survive float rounding.
    q = orthonormal(times(x, orthonormal(transposed_times(x, q, buffer)), buffer));
  }
  // X^T Q = (Q^T X)^T: the right singular vectors of the projection Q^T X are the left ones of it.
  const Eigen::BDCSVD<Matrix> svd(transposed_times(x, q, buffer), Eigen::ComputeThinU);
  TruncatedSvd out;
  out.vectors = svd.matrixU().leftCols(rank);
  out.values = svd.singularValues().head(rank);
  for (long j = 0; j < out.vectors.cols(); ++j) {
    Eigen::Index largest = 0;
    out.vectors.col(j).cwiseAbs().maxCoeff(&largest);
    if (out.vectors(largest, j) < 0) out.vectors.col(j) *= -1.0f;
  }
  return out;
}

}  // namespace hernav::nn
