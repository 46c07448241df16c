// Encodes every reachable pose of every scene once with the frozen encoder (the pose cache
// carried through to latent codes), so training never renders or encodes a frame twice.
#pragma once
#include "hernav/ae/encoder.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/task/observation.hpp"

namespace hernav::rl {

// Adds one table entry per scene of `env` and fills it.
void encode_all_poses(sim::Env& env, ae::FrozenEncoder& encoder, task::LatentTable& table);

}  // namespace hernav::rl
