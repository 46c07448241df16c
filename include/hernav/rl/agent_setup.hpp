// What training and evaluation both need to put an agent into an env: the network sizes the
// config implies, the observation layout, the task's rules, the run folder's checkpoint files,
// and the latent code of every pose through the frozen encoder.
#pragma once
#include <filesystem>
#include <vector>

#include "hernav/ae/encoder.hpp"
#include "hernav/rl/latent_cache.hpp"
#include "hernav/rl/latent_transform.hpp"
#include "hernav/rl/observation.hpp"
#include "hernav/rl/replay.hpp"
#include "hernav/rl/rl_config.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/sim/sim_config.hpp"

namespace hernav::rl {

// The network sizes the config implies: the encoder's code of `latent` numbers (or as many of its
// principal components as rl.train.latent_components asks for), the position when rl.inputs
// says so, the goal, and one-hot actions of the action set.
NetworkConfig network_for(const RlConfig& rl, int latent, int actions);
ObservationLayout layout_for(const NetworkConfig& network);
TaskRules rules_for(const sim::SimConfig& sim, const RlConfig& rl);

std::filesystem::path agent_checkpoint(const std::filesystem::path& run_dir);
// Where MPI rank r > 0 keeps its own state (replay, RNG) to resume from: agent_latest.rank<r>.ckpt.
std::filesystem::path agent_rank_checkpoint(const std::filesystem::path& run_dir, int rank);
// The encoder the agent sees: rl.train.encoder, else the run folder's ae_best.ckpt.
std::filesystem::path encoder_checkpoint(const RlConfig& rl, const std::filesystem::path& run_dir);

// The env config of greedy evaluation: the thesis's protocol (a collision ends the episode as a
// failure, whatever the training rule), on `scenes` when given, else rl.eval.scenes, else sim.scenes.
sim::SimConfig evaluation_config(const sim::SimConfig& sim, const RlConfig& rl,
                                 const std::vector<std::filesystem::path>& scenes = {});

// The latent code of every reachable pose of env's scenes, through `transform` unless it is empty.
LatentTable encode_scenes(sim::Env& env, ae::FrozenEncoder& encoder, const LatentTransform& transform = {});

}  // namespace hernav::rl
