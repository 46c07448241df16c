// What training and evaluation both need to put an agent into a task: the network sizes the
// config implies, the observation layout, the encoder's checkpoint, the scenes evaluation runs
// on, and the latent code of every pose through the frozen encoder.
#pragma once
#include <filesystem>
#include <vector>

#include "hernav/ae/encoder.hpp"
#include "hernav/rl/latent_cache.hpp"
#include "hernav/rl/latent_transform.hpp"
#include "hernav/rl/rl_config.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/sim/sim_config.hpp"
#include "hernav/task/observation.hpp"

namespace hernav::rl {

// The network sizes the config implies: the encoder's code of `latent` numbers (or as many of its
// principal components as rl.train.latent_components asks for) and the depth strip, the
// position when rl.inputs says so, the goal, and one-hot actions of the action set.
NetworkConfig network_for(const RlConfig& rl, int latent, int actions);
// The observation's layout for that network; `cell_m` is the grid's cell size (sim.grid_size) and
// `success_m` the task's success distance, where the map's way leads.
task::ObservationLayout layout_for(const NetworkConfig& network, double cell_m, double success_m);

// The encoder the agent sees: rl.train.encoder, else the run folder's.
std::filesystem::path encoder_checkpoint(const RlConfig& rl, const std::filesystem::path& run_dir);

// The scenes of greedy evaluation: `scenes` when given, else rl.eval.scenes, else sim.scenes.
sim::SimConfig evaluation_scenes(const sim::SimConfig& sim, const RlConfig& rl,
                                 const std::vector<std::filesystem::path>& scenes = {});

// The latent code of every reachable pose of env's scenes, through `transform` unless it is empty,
// then its depth strip when `strip` is on, and its closed moves with `map_way` (rl.map_way);
// `cache` (rl.train.latent_cache) keeps each room's codes, strips and moves on disk (latent_cache.hpp).
task::LatentTable encode_scenes(sim::Env& env, ae::FrozenEncoder& encoder, const LatentTransform& transform = {},
                                const std::filesystem::path& cache = {}, const task::DepthStripConfig& strip = {},
                                bool map_way = false);

// `codes` with every pose's depth strip after its code; `codes` itself when the strip is off.
task::LatentTable with_depth_strips(sim::Env& env, task::LatentTable codes, const task::DepthStripConfig& strip,
                                    const std::filesystem::path& cache = {});

// `codes` with every pose's closed moves (task/way_map.hpp) when `map_way`; `codes` itself otherwise.
task::LatentTable with_closed_moves(sim::Env& env, task::LatentTable codes, bool map_way,
                                    const std::filesystem::path& cache = {});

}  // namespace hernav::rl
