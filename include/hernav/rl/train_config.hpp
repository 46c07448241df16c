// `rl.train` and `rl.eval`: the agent's training loop (thesis algorithm 5) and its evaluation.
#pragma once
#include <vector>

#include "hernav/core/config_schema.hpp"
#include "hernav/task/goal_split.hpp"

namespace hernav::rl {

// rl.train.update_batch: sequences per update with envs > 1, envs x batch_size (scaled) or batch_size (fixed).
enum class UpdateBatch { scaled, fixed };
constexpr auto enum_names(UpdateBatch) {
  return config::names<UpdateBatch>({{UpdateBatch::scaled, "scaled"}, {UpdateBatch::fixed, "fixed"}});
}

struct TrainLoopConfig {
  int episodes = 15000;
  int updates_per_episode = 40;
  int envs = 1;                   // environments stepped together (docs/scaling.md)
  UpdateBatch update_batch = UpdateBatch::scaled;  // per update: envs x batch_size sequences, or batch_size
  int warmup_transitions = 1000;  // no updates until the replay holds this many
  int eval_every = 4000;          // greedy evaluation every N episodes
  int eval_episodes = 100;
  int checkpoint_every = 100;     // episodes between checkpoints (and train.csv flushes)
  config::Path encoder;           // empty: the run folder's ae_best.ckpt
  config::Path latent_cache;      // empty: off; else a folder of every room's codes, per encoder
  bool normalize_latents = true;  // standardise each latent dimension over the training poses
  int latent_components = 0;      // > 0: the network sees the code's leading principal components
  bool resume = true;

  // Replay samples of batch_size behind each update: envs of them, or one with update_batch: fixed.
  int batches_per_update() const { return update_batch == UpdateBatch::fixed ? 1 : envs; }

  template <class V>
  void visit(V& v) {
    v.field("episodes", episodes, "training episodes (thesis: 15000)", config::Range{1, 1e9});
    v.field("updates_per_episode", updates_per_episode, "gradient updates after each episode (thesis: 40)",
            config::Range{0, 1e6});
    v.field("envs", envs,
            "environments stepped in parallel on worker threads, actions from one batched forward pass; "
            "after each round of envs episodes, updates_per_episode updates (of update_batch sequences; "
            "docs/scaling.md)",
            config::Range{1, 1024});
    v.field("update_batch", update_batch,
            "sequences per update when envs > 1: scaled = envs x batch_size (each episode replays as many "
            "sequences as with one env), fixed = batch_size (OpenAI baselines' HER with parallel rollouts: "
            "each episode replays 1/envs as many and costs about 1/envs the time; docs/scaling.md)");
    v.field("warmup_transitions", warmup_transitions, "transitions in the replay before updates start",
            config::Range{0, 1e9});
    v.field("eval_every", eval_every, "greedy evaluation every N episodes (thesis: 4000)", config::Range{1, 1e9});
    v.field("eval_episodes", eval_episodes, "episodes per evaluation (thesis: 100)", config::Range{1, 1e7});
    v.field("checkpoint_every", checkpoint_every, "episodes between checkpoints", config::Range{1, 1e9});
    v.field("encoder", encoder,
            "autoencoder checkpoint (empty: <run_dir>/ae_best.ckpt); its own architecture, whatever ae.model says");
    v.field("latent_cache", latent_cache,
            "folder that keeps every room's pose codes per encoder, camera and room, so that runs on the same rooms "
            "encode each pose once (empty: off; experiments use shared/latent-cache)");
    v.field("normalize_latents", normalize_latents, "standardise latent codes per dimension (over training poses)");
    v.field("latent_components", latent_components,
            "0: the network sees the encoder's whole code; N: only its N leading principal components over "
            "the training poses, each scaled to unit variance (a smaller, faster LSTM input; docs/agent.md)",
            config::Range{0, 65536});
    v.field("resume", resume, "continue from <run_dir>/agent_latest.ckpt when there is one");
  }
};

struct EvalConfig {
  int episodes = 100;
  std::vector<config::Path> scenes;  // empty: sim.scenes
  int seed = 12345;                  // evaluation episodes are the same for every checkpoint
  task::GoalSet goals = task::GoalSet::train;  // which goals (task.goal_split) the episodes draw

  template <class V>
  void visit(V& v) {
    v.field("episodes", episodes, "greedy episodes", config::Range{1, 1e7});
    v.field("scenes", scenes, "scenes to evaluate on (empty: sim.scenes)");
    v.field("goals", goals,
            "goals of the evaluation episodes: train, validation (the held-out goal blocks, task.goal_split) or any");
    v.field("seed", seed, "seed of the evaluation episodes (the same set for every checkpoint)",
            config::Range{0, 2147483647});
  }
};

}  // namespace hernav::rl
