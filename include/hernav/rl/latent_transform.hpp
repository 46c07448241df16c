// What the agent does to the frozen encoder's codes before its network sees them, fitted once
// over the training poses and kept in the agent's checkpoint, so that acting anywhere (training,
// `hernav eval`, hernav.load_agent) transforms a code the same way.
#pragma once
#include <Eigen/Core>

#include <vector>

#include "hernav/task/observation.hpp"

namespace hernav::rl {

// Standardises each dimension, (z - mean) / std, and then, with `components` fitted, keeps the
// code's leading principal components, each scaled to unit variance (rl.train.latent_components):
// fewer inputs for the LSTM's input projection, most of an update's arithmetic (docs/agent.md).
struct LatentTransform {
  std::vector<float> mean;    // per encoder dimension; empty: codes pass unchanged
  std::vector<float> stddev;  // ones when the code is projected but not standardised
  Eigen::MatrixXf components;  // out x encoder dimensions; no rows: no projection

  bool empty() const { return mean.empty(); }
  bool projects() const { return components.rows() > 0; }
  // The size of a transformed code, given the encoder's.
  int out_dim(int in_dim) const { return projects() ? static_cast<int>(components.rows()) : in_dim; }

  // Over every pose of the table's first `scenes` scenes (the training rooms). `components` 0
  // keeps every dimension; otherwise it must lie in 1..table.dim().
  static LatentTransform fit(const task::LatentTable& table, int scenes, bool standardize, int components);
  // A new table of out_dim(table.dim()) numbers per code.
  task::LatentTable apply(const task::LatentTable& table) const;
  // One code: in_dim floats from `in`, out_dim(in_dim) floats to `out` (they must not overlap
  // when projecting).
  void apply(const float* in, int in_dim, float* out) const;
};

}  // namespace hernav::rl
