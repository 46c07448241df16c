// The randomised SVD against an exact one on matrices whose answer is known: the subspace it
// finds, its singular values, its rank-k reconstruction against the best one, rows read in
// uneven blocks, the same bits on one thread or two, and bad sizes refused.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>

#include "hernav/core/error.hpp"
#include "hernav/core/rng.hpp"
#include "hernav/nn/randomized_svd.hpp"
#include "../support/scoped_threads.hpp"

namespace hernav::nn {
namespace {

using Matrix = Eigen::MatrixXf;

Matrix orthonormal_columns(long rows, long cols, Rng& rng) {
  Matrix a(rows, cols);
  for (long j = 0; j < cols; ++j)
    for (long i = 0; i < rows; ++i) a(i, j) = static_cast<float>(rng.normal());
  const Eigen::HouseholderQR<Matrix> qr(a);
  return qr.householderQ() * Matrix::Identity(rows, cols);
}

// U diag(s) V^T with s_i = 0.8^i (i < 60), plus noise of 1e-4 per entry.
Matrix decaying_matrix(long rows, long cols, std::uint64_t seed) {
  Rng rng(seed);
  const long r = 60;
  Eigen::VectorXf s(r);
  for (long i = 0; i < r; ++i) s(i) = static_cast<float>(std::pow(0.8, double(i)));
  Matrix x = orthonormal_columns(rows, r, rng) * s.asDiagonal() * orthonormal_columns(cols, r, rng).transpose();
  for (long j = 0; j < cols; ++j)
    for (long i = 0; i < rows; ++i) x(i, j) += static_cast<float>(1e-4 * rng.normal());
  return x;
}

RowBlocks rows_of(const Matrix& x, long block) {
  RowBlocks b;
  b.rows = x.rows();
  b.cols = x.cols();
  b.block = block;
  b.read = [&x](long begin, long end, float* out) {
    for (long i = begin; i < end; ++i)
      for (long j = 0; j < x.cols(); ++j) *out++ = x(i, j);
  };
  return b;
}

TEST(RandomizedSvd, FindsTheLeadingSubspaceOfAnExactSvd) {
  const Matrix x = decaying_matrix(400, 150, 3);
  const int k = 12;
  const TruncatedSvd r = randomized_svd(rows_of(x, 37), k, 11);
  const Eigen::JacobiSVD<Eigen::MatrixXd> exact(x.cast<double>(), Eigen::ComputeThinV);
  const Eigen::MatrixXd v = exact.matrixV().leftCols(k);
  ASSERT_EQ(r.vectors.rows(), 150);
  ASSERT_EQ(r.vectors.cols(), k);
  // Orthonormal columns.
  EXPECT_LT((r.vectors.transpose() * r.vectors - Matrix::Identity(k, k)).cwiseAbs().maxCoeff(), 1e-5);
  // The largest principal angle between the two subspaces: cos = the smallest singular value of V_r^T V_e.
  const Eigen::JacobiSVD<Eigen::MatrixXd> overlap(r.vectors.cast<double>().transpose() * v);
  const double cos_largest = overlap.singularValues().minCoeff();
  EXPECT_LT(std::sqrt(std::max(0.0, 1 - cos_largest * cos_largest)), 1e-3);
  for (int i = 0; i < k; ++i) EXPECT_NEAR(r.values(i), exact.singularValues()(i), 1e-4 * exact.singularValues()(0)) << i;
  // The rank-k reconstruction is as good as the best one, to within a part in a thousand.
  const Eigen::MatrixXd xd = x.cast<double>();
  const double best = (xd - xd * v * v.transpose()).norm();
  const Eigen::MatrixXd vr = r.vectors.cast<double>();
  EXPECT_LT((xd - xd * vr * vr.transpose()).norm(), 1.001 * best);
  // Each vector's largest entry is positive.
  for (int j = 0; j < k; ++j) {
    Eigen::Index at = 0;
    r.vectors.col(j).cwiseAbs().maxCoeff(&at);
    EXPECT_GT(r.vectors(at, j), 0.0f) << j;
  }
}

TEST(RandomizedSvd, WithoutPowerIterationsTheSubspaceIsRougher) {
  // The refinement is what makes the answer exact here: without it the flat tail of the spectrum leaks in.
  const Matrix x = decaying_matrix(400, 150, 5);
  const Eigen::JacobiSVD<Eigen::MatrixXd> exact(x.cast<double>(), Eigen::ComputeThinV);
  const Eigen::MatrixXd v = exact.matrixV().leftCols(20);
  const auto angle = [&](int power_iterations) {
    const TruncatedSvd r = randomized_svd(rows_of(x, 64), 20, 2, 2, power_iterations);
    const Eigen::JacobiSVD<Eigen::MatrixXd> overlap(r.vectors.cast<double>().transpose() * v);
    const double c = overlap.singularValues().minCoeff();
    return std::sqrt(std::max(0.0, 1 - c * c));
  };
  EXPECT_GT(angle(0), 10 * angle(2));
}

TEST(RandomizedSvd, SameBitsOnOneThreadOrTwoAndForASeed) {
  const Matrix x = decaying_matrix(700, 300, 7);
  const auto run = [&](int threads, std::uint64_t seed) {
    test::ScopedThreads scope(threads);
    return randomized_svd(rows_of(x, 100), 16, seed);
  };
  const TruncatedSvd one = run(1, 4), two = run(2, 4), again = run(1, 4), other = run(1, 5);
  EXPECT_TRUE(one.vectors == two.vectors);
  EXPECT_TRUE(one.values == two.values);
  EXPECT_TRUE(one.vectors == again.vectors);
  EXPECT_FALSE(one.vectors == other.vectors) << "another seed draws another test matrix";
}

TEST(RandomizedSvd, SizesItCannotServeAreRefused) {
  const Matrix x = decaying_matrix(40, 30, 1);
  EXPECT_THROW(randomized_svd(rows_of(x, 8), 25, 1), Error);  // 25 + 10 > 30
  EXPECT_THROW(randomized_svd(rows_of(x, 8), 0, 1), Error);
  RowBlocks none = rows_of(x, 8);
  none.read = nullptr;
  EXPECT_THROW(randomized_svd(none, 4, 1), Error);
}

}  // namespace
}  // namespace hernav::nn
