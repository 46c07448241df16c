// `hernav train`: the DRQN agent with hindsight replay (thesis algorithms 5 and 6) on the frozen
// encoder's codes. Writes into the run folder agent_latest.ckpt (networks, target, optimiser, ε,
// RNG, episode counter, the replay and its HER state: a run resumes from it, after kill -9 too),
// train.csv (one row per episode), eval.csv (one row per evaluation) and the figures.
// rl.train.envs > 1 steps that many environments together; under mpirun every rank trains its
// own episodes and the ranks average their gradients (docs/scaling.md).
#pragma once
#include <cstdint>
#include <filesystem>

#include "hernav/nn/precision.hpp"
#include "hernav/rl/rl_config.hpp"
#include "hernav/sim/sim_config.hpp"
#include "hernav/task/measures.hpp"
#include "hernav/task/task_config.hpp"

namespace hernav::rl {

struct AgentTrainSummary {
  int episodes = 0;
  int start_episode = 0;
  double seconds = 0;
  double episodes_per_s = 0;
  double updates_per_s = 0;  // over the whole loop: environment, replay and updates together
  std::int64_t updates = 0;
  std::int64_t sequences = 0;  // replayed sequences behind those updates, on this rank
  task::EvalMetrics last_eval;
};

// Stops after `stop_after` episodes of this call when > 0 (benchmarks, tests of resuming). The
// Q-networks' products run in `precision` (nn/precision.hpp; resolved). The encoder is
// rl.train.encoder (else the run folder's), with the architecture its checkpoint holds.
AgentTrainSummary train_agent(const sim::SimConfig& sim, const task::TaskConfig& task, const RlConfig& rl,
                              const std::filesystem::path& run_dir, std::uint64_t seed, int stop_after = 0,
                              nn::Precision precision = nn::Precision::fp32);

// The seed of the rank's episode/replay stream: episodes, replay sampling and HER draw from an
// Rng seeded with this (the networks use `seed` itself, the same on every rank).
std::uint64_t episode_stream_seed(std::uint64_t seed, int rank);

}  // namespace hernav::rl
