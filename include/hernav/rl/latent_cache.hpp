// Encodes every reachable pose of every scene once with the frozen encoder (the pose cache
// carried through to latent codes), so training never renders or encodes a frame twice.
#pragma once
#include <array>
#include <vector>

#include "hernav/ae/encoder.hpp"
#include "hernav/rl/observation.hpp"
#include "hernav/sim/env.hpp"

namespace hernav::rl {

// Per-dimension standardisation of latent codes: (z - mean) / std.
struct LatentScaler {
  std::vector<float> mean;
  std::vector<float> stddev;
  bool empty() const { return mean.empty(); }
  static LatentScaler fit(const LatentTable& table, int scenes);
  void apply(LatentTable& table) const;
  // One code of table.dim() floats, in place (an agent acting on codes it was handed).
  void apply(float* code) const;
};

// Adds one table entry per scene of `env` and fills it.
void encode_all_poses(sim::Env& env, ae::FrozenEncoder& encoder, LatentTable& table);

}  // namespace hernav::rl
