// `hernav bench drqn`: the training loop's updates/s and episodes/s (environment, replay, HER and
// updates together) beside the bare update rate of the same network measured in the same process,
// so their ratio says what the loop costs on top; or rl.train.envs 1, then 2 with each
// update_batch, back to back. The loop runs on a scratch run folder with a freshly initialised
// encoder (its cost does not depend on the weights). Under mpirun every rank trains (call these on
// every rank) and the rates count the episodes of all ranks (docs/scaling.md).
#pragma once
#include "hernav/core/json_writer.hpp"
#include "hernav/pipeline/config.hpp"
#include "hernav/rl/train_config.hpp"

namespace hernav::pipeline {

struct DrqnBenchOptions {
  int episodes = 60;  // training episodes to time
};

// The loop with the config's rl.train.envs and update_batch.
struct DrqnBenchResult {
  double updates_per_s = 0;
  double episodes_per_s = 0;
  double bare_updates_per_s = 0;  // the same update shape on random sequences, nothing else
  double sequences_per_s = 0;     // replayed sequences, all ranks
  int updates_per_episode = 0;
  int episodes = 0;
  int envs = 0;
  rl::UpdateBatch update_batch = rl::UpdateBatch::scaled;
  int threads = 0;
  bool adapt_threads = false;
  int ranks = 1;

  double loop_over_bare() const { return updates_per_s / bare_updates_per_s; }
};

DrqnBenchResult bench_drqn(const Config& config, const DrqnBenchOptions& options);

// {"updates_per_s": ..., "episodes_per_s": ..., "bare_updates_per_s": ..., "loop_over_bare": ...,
//  "sequences_per_s": ..., "updates_per_episode": ..., "episodes": ..., "envs": ..., "update_batch": ...,
//  "threads": ..., "adapt_threads": ..., "ranks": ...}
JsonObject to_json(const DrqnBenchResult& result);

// rl.train.envs 1 (update_batch scaled), then envs 2 with update_batch scaled and fixed.
struct EnvsBenchResult {
  struct Loop {
    double episodes_per_s = 0;
    double sequences_per_s = 0;  // replayed sequences, all ranks
  };
  Loop envs1, envs2_scaled, envs2_fixed;
  int updates_per_episode = 0;
  int episodes = 0;
  int threads = 0;
  bool adapt_threads = false;
  int ranks = 1;

  double scaled_over_envs1() const { return envs2_scaled.episodes_per_s / envs1.episodes_per_s; }
  double fixed_over_envs1() const { return envs2_fixed.episodes_per_s / envs1.episodes_per_s; }
};

EnvsBenchResult bench_drqn_envs(const Config& config, const DrqnBenchOptions& options);

// {"episodes_per_s_envs1": ..., "episodes_per_s_envs2_scaled": ..., "episodes_per_s_envs2_fixed": ...,
//  "envs2_scaled_over_envs1": ..., "envs2_fixed_over_envs1": ..., "sequences_per_s_envs1": ...,
//  "sequences_per_s_envs2_scaled": ..., "sequences_per_s_envs2_fixed": ..., "updates_per_episode": ...,
//  "episodes": ..., "threads": ..., "adapt_threads": ..., "ranks": ...}
JsonObject to_json(const EnvsBenchResult& result);

}  // namespace hernav::pipeline
