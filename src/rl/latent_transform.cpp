#include "hernav/rl/latent_transform.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "hernav/core/error.hpp"

namespace hernav::rl {

namespace {

// Every pose's code of the first `scenes` scenes, one row each, in double.
Eigen::MatrixXd codes_of(const task::LatentTable& table, int scenes) {
  Eigen::Index rows = 0;
  for (int s = 0; s < scenes; ++s) rows += table.poses(s);
  Eigen::MatrixXd x(rows, table.dim());
  Eigen::Index row = 0;
  for (int s = 0; s < scenes; ++s)
    for (int p = 0; p < table.poses(s); ++p, ++row)
      x.row(row) = Eigen::Map<const Eigen::VectorXf>(table.code(s, p), table.dim()).cast<double>().transpose();
  return x;
}

}  // namespace

LatentTransform LatentTransform::fit(const task::LatentTable& table, int scenes, bool standardize, int components) {
  if (components < 0 || components > table.dim())
    fail("rl.train.latent_components: expected 0 (every dimension) to the encoder's ", table.dim(), ", got ",
         components);
  LatentTransform t;
  if (!standardize && components == 0) return t;
  Eigen::MatrixXd x = codes_of(table, scenes);
  if (x.rows() < 2) fail("latent transform: fitted on ", x.rows(), " pose(s); it needs at least 2");
  const Eigen::RowVectorXd mean = x.colwise().mean();
  x.rowwise() -= mean;
  Eigen::RowVectorXd stddev = Eigen::RowVectorXd::Ones(x.cols());
  if (standardize) {
    stddev = (x.colwise().squaredNorm() / static_cast<double>(x.rows())).cwiseMax(1e-8).cwiseSqrt();
    x.array().rowwise() /= stddev.array();
  }
  for (Eigen::Index d = 0; d < x.cols(); ++d) {
    t.mean.push_back(static_cast<float>(mean(d)));
    t.stddev.push_back(static_cast<float>(stddev(d)));
  }
  if (components == 0) return t;
  // The covariance's eigenvectors, largest eigenvalue last; each kept axis is divided by the
  // square root of its variance, so every input the LSTM sees has unit variance, as standardised
  // codes do.
  const Eigen::MatrixXd covariance = (x.transpose() * x) / static_cast<double>(x.rows());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  if (solver.info() != Eigen::Success) fail("latent transform: the codes' covariance has no eigen-decomposition");
  const Eigen::Index dim = x.cols();
  t.components.resize(components, dim);
  for (int k = 0; k < components; ++k) {
    const Eigen::Index axis = dim - 1 - k;
    Eigen::VectorXd u = solver.eigenvectors().col(axis);
    // An eigenvector's sign is arbitrary: fix it so the largest entry is positive.
    Eigen::Index largest = 0;
    u.cwiseAbs().maxCoeff(&largest);
    if (u(largest) < 0) u = -u;
    const double scale = 1.0 / std::sqrt(std::max(solver.eigenvalues()(axis), 1e-12));
    t.components.row(k) = (u * scale).cast<float>().transpose();
  }
  return t;
}

task::LatentTable LatentTransform::apply(const task::LatentTable& table) const {
  task::LatentTable out(out_dim(table.dim()));
  for (int s = 0; s < table.scenes(); ++s) {
    const int scene = out.add_scene(table.poses(s));
    for (int p = 0; p < table.poses(s); ++p) apply(table.code(s, p), table.dim(), out.code(scene, p));
  }
  return out;
}

void LatentTransform::apply(const float* in, int in_dim, float* out) const {
  if (empty()) {
    std::copy_n(in, in_dim, out);
    return;
  }
  if (static_cast<std::size_t>(in_dim) != mean.size())
    fail("latent transform: fitted on codes of ", mean.size(), " numbers, given one of ", in_dim);
  if (!projects()) {
    for (int d = 0; d < in_dim; ++d) out[d] = (in[d] - mean[d]) / stddev[d];
    return;
  }
  Eigen::VectorXf standard(in_dim);
  for (int d = 0; d < in_dim; ++d) standard(d) = (in[d] - mean[d]) / stddev[d];
  Eigen::Map<Eigen::VectorXf>(out, components.rows()) = components * standard;
}

}  // namespace hernav::rl
