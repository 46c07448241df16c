// Encodes every reachable pose of every scene once with the frozen encoder (the pose cache
// carried through to latent codes), so training never renders or encodes a frame twice; and,
// with a cache folder, keeps each room's codes on disk so that the next run on the same room,
// encoder and camera reads them instead (a 100-room run spent most of its encoding time there).
#pragma once
#include <filesystem>

#include "hernav/ae/encoder.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/task/depth_strip.hpp"
#include "hernav/task/observation.hpp"

namespace hernav::rl {

// Adds one table entry per scene of `env` and fills it; with `cache` (a folder), each scene's
// codes come from cache/<key>.codes when the file is there and whole, and are written there
// otherwise. The key is a CRC-32 of the encoder checkpoint's bytes, its precision, the sim config
// (camera, grid, randomisation; not the scene list) and the scene.yaml's bytes.
void encode_all_poses(sim::Env& env, ae::FrozenEncoder& encoder, task::LatentTable& table,
                      const std::filesystem::path& cache = {});

// The same for the depth strip of every pose (`table` of strip.size() numbers; env's camera must
// render depth), cached as cache/<key>.strips, keyed by the strip's shape, the sim config and
// the scene.
void strip_all_poses(sim::Env& env, const task::DepthStripConfig& strip, task::LatentTable& table,
                     const std::filesystem::path& cache = {});

// Every pose's closed moves (task::closed_moves) into `table`, which holds env's scenes already;
// cached as cache/<key>.moves, keyed by the sim config (camera, body, grid) and the scene.
void close_all_poses(sim::Env& env, task::LatentTable& table, const std::filesystem::path& cache = {});

}  // namespace hernav::rl
