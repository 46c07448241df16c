#include "hernav/pipeline/bench_drqn.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/ae/autoencoder.hpp"
#include "hernav/core/mpi.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/core/threads.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/drqn_network.hpp"
#include "hernav/rl/trainer.hpp"

namespace hernav::pipeline {
namespace {

// Seconds per bare double-Q update on random sequences of the loop's update shape (`batch`
// sequences: batch_size, times envs with update_batch: scaled).
double bare_update_seconds(const rl::NetworkConfig& network, const rl::RlConfig& rl, int batch, int iterations) {
  rl::DoubleQLearner learner(network, rl.update, 1);
  const int tau = rl.replay.sequence_length;
  const rl::SequenceBatch seq = rl::random_sequence_batch(network, tau, batch, 11);
  learner.update(seq);  // warm-up: buffers allocated
  const auto began = std::chrono::steady_clock::now();
  for (int k = 0; k < iterations; ++k) learner.update(seq);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count() / iterations;
}

// The training loop on a scratch run with a freshly initialised encoder (the loop's cost does not
// depend on its weights), with `envs` environments and the given rl.train.update_batch.
rl::AgentTrainSummary time_loop(const Config& config, int episodes, int envs, rl::UpdateBatch update_batch) {
  const auto run = std::filesystem::temp_directory_path() / ("hernav_bench_drqn_" + std::to_string(::getpid()));
  std::filesystem::remove_all(run);
  std::filesystem::create_directories(run);
  {
    ae::Autoencoder<float> model(config.ae.model, 1);
    nn::Checkpoint c;
    ae::put_model(c, model, ae::Normalizer());
    c.save(RunFiles(run).ae_best());
  }
  rl::RlConfig rl = config.rl;
  rl.train.episodes = episodes;
  rl.train.envs = envs;
  rl.train.update_batch = update_batch;
  rl.train.warmup_transitions = 0;
  rl.train.eval_every = 1 << 30;
  rl.train.checkpoint_every = 1 << 30;
  rl.train.encoder = config::Path{RunFiles(run).ae_best().string()};
  rl.train.resume = false;
  rl::AgentTrainSummary loop;
  try {
    loop = rl::train_agent(config.sim, config.task, rl, run, static_cast<std::uint64_t>(config.seed), 0,
                           nn::resolve_precision(config.precision));
  } catch (...) {
    std::filesystem::remove_all(run);
    throw;
  }
  std::filesystem::remove_all(run);
  return loop;
}

// Replayed sequences per second over all ranks (each rank's updates take the same number).
double sequences_per_s(const rl::AgentTrainSummary& s, int ranks) {
  return s.updates > 0 ? s.updates_per_s * double(s.sequences) / double(s.updates) * ranks : 0.0;
}

}  // namespace

DrqnBenchResult bench_drqn(const Config& config, const DrqnBenchOptions& options) {
  DrqnBenchResult r;
  r.threads = set_thread_count(config.threads, config.adapt_threads);
  r.adapt_threads = config.adapt_threads;
  r.ranks = mpi::size();
  r.episodes = options.episodes;
  r.envs = config.rl.train.envs;
  r.update_batch = config.rl.train.update_batch;
  r.updates_per_episode = config.rl.train.updates_per_episode;
  const rl::AgentTrainSummary loop = time_loop(config, options.episodes, r.envs, r.update_batch);
  r.updates_per_s = loop.updates_per_s;
  r.episodes_per_s = loop.episodes_per_s;
  r.sequences_per_s = sequences_per_s(loop, r.ranks);
  const auto network = rl::network_for(config.rl, config.ae.model.latent, sim::action_count(config.sim.actions));
  const int batch = config.rl.replay.batch_size * config.rl.train.batches_per_update();
  r.bare_updates_per_s = 1.0 / bare_update_seconds(network, config.rl, batch, 50);
  return r;
}

JsonObject to_json(const DrqnBenchResult& r) {
  JsonObject json;
  json.add("updates_per_s", r.updates_per_s)
      .add("episodes_per_s", r.episodes_per_s)
      .add("bare_updates_per_s", r.bare_updates_per_s)
      .add("loop_over_bare", r.loop_over_bare())
      .add("sequences_per_s", r.sequences_per_s)
      .add("updates_per_episode", r.updates_per_episode)
      .add("episodes", r.episodes)
      .add("envs", r.envs)
      .add("update_batch", config::name_of(r.update_batch))
      .add("threads", r.threads)
      .add("adapt_threads", r.adapt_threads)
      .add("ranks", r.ranks);
  return json;
}

EnvsBenchResult bench_drqn_envs(const Config& config, const DrqnBenchOptions& options) {
  EnvsBenchResult r;
  r.threads = set_thread_count(config.threads, config.adapt_threads);
  r.adapt_threads = config.adapt_threads;
  r.ranks = mpi::size();
  r.episodes = options.episodes;
  r.updates_per_episode = config.rl.train.updates_per_episode;
  const auto loop = [&](int envs, rl::UpdateBatch update_batch) {
    const rl::AgentTrainSummary s = time_loop(config, options.episodes, envs, update_batch);
    return EnvsBenchResult::Loop{s.episodes_per_s, sequences_per_s(s, r.ranks)};
  };
  r.envs1 = loop(1, rl::UpdateBatch::scaled);
  r.envs2_scaled = loop(2, rl::UpdateBatch::scaled);
  r.envs2_fixed = loop(2, rl::UpdateBatch::fixed);
  return r;
}

JsonObject to_json(const EnvsBenchResult& r) {
  JsonObject json;
  json.add("episodes_per_s_envs1", r.envs1.episodes_per_s)
      .add("episodes_per_s_envs2_scaled", r.envs2_scaled.episodes_per_s)
      .add("episodes_per_s_envs2_fixed", r.envs2_fixed.episodes_per_s)
      .add("envs2_scaled_over_envs1", r.scaled_over_envs1())
      .add("envs2_fixed_over_envs1", r.fixed_over_envs1())
      .add("sequences_per_s_envs1", r.envs1.sequences_per_s)
      .add("sequences_per_s_envs2_scaled", r.envs2_scaled.sequences_per_s)
      .add("sequences_per_s_envs2_fixed", r.envs2_fixed.sequences_per_s)
      .add("updates_per_episode", r.updates_per_episode)
      .add("episodes", r.episodes)
      .add("threads", r.threads)
      .add("adapt_threads", r.adapt_threads)
      .add("ranks", r.ranks);
  return json;
}

}  // namespace hernav::pipeline
