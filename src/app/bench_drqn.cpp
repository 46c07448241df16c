// `hernav bench drqn [config] [--episodes N] [--compare-envs] [--json]`: the training loop's
// updates/s and episodes/s (environment, replay, HER and updates together) beside the bare update
// rate of the same network measured in the same process, so their ratio says what the loop costs
// on top. --compare-envs times rl.train.envs 1, then 2 with each update_batch, back to back.
// Under mpirun every rank trains and rank 0 reports the episodes of all ranks per second
// (docs/scaling.md).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/app/cli.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/mpi.hpp"
#include "hernav/core/threads.hpp"
#include "hernav/rl/trainer.hpp"

namespace hernav::app {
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
rl::AgentTrainSummary time_loop(const Config& config, int episodes, int envs, const std::string& update_batch) {
  const auto run = std::filesystem::temp_directory_path() / ("hernav_bench_drqn_" + std::to_string(::getpid()));
  std::filesystem::remove_all(run);
  std::filesystem::create_directories(run);
  {
    ae::Autoencoder<float> model(config.ae.model, 1);
    nn::Checkpoint c;
    ae::put_model(c, model, ae::Normalizer());
    c.save(run / "ae_best.ckpt");
  }
  rl::RlConfig rl = config.rl;
  rl.train.episodes = episodes;
  rl.train.envs = envs;
  rl.train.update_batch = update_batch;
  rl.train.warmup_transitions = 0;
  rl.train.eval_every = 1 << 30;
  rl.train.checkpoint_every = 1 << 30;
  rl.train.encoder = config::Path{(run / "ae_best.ckpt").string()};
  rl.train.resume = false;
  rl::AgentTrainSummary loop;
  try {
    loop = rl::train_agent(config.sim, config.ae.model, rl, run, static_cast<std::uint64_t>(config.seed));
  } catch (...) {
    std::filesystem::remove_all(run);
    throw;
  }
  std::filesystem::remove_all(run);
  return loop;
}

}  // namespace

void add_bench_drqn(CLI::App& bench) {
  struct Options {
    ConfigOptions config;
    int episodes = 60;
    bool json = false;
    bool compare_envs = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = bench.add_subcommand("drqn", "training-loop updates/s and episodes/s against the bare update rate");
  add_config_options(*command, options->config, /*with_run_dir=*/false);
  command->add_option("--episodes", options->episodes, "training episodes to time")->check(CLI::Range(2, 100000));
  command->add_flag("--json", options->json, "print one JSON object");
  command->add_flag("--compare-envs", options->compare_envs,
                    "time rl.train.envs 1, then 2 with update_batch scaled and fixed, back to back, and print "
                    "the ratios of their episodes/s");
  command->callback([options] {
    Config config = options->config.load();
    const int threads = set_thread_count(config.threads, config.adapt_threads);
    const int ranks = mpi::size();
    // Replayed sequences per second over all ranks (each rank's updates take the same number).
    const auto sequences_per_s = [&](const rl::AgentTrainSummary& s) {
      return s.updates > 0 ? s.updates_per_s * double(s.sequences) / double(s.updates) * ranks : 0.0;
    };
    if (options->compare_envs) {
      const rl::AgentTrainSummary one = time_loop(config, options->episodes, 1, "scaled");
      const rl::AgentTrainSummary scaled = time_loop(config, options->episodes, 2, "scaled");
      const rl::AgentTrainSummary fixed = time_loop(config, options->episodes, 2, "fixed");
      if (mpi::rank() != 0) return;
      char json[768];
      std::snprintf(json, sizeof json,
                    "{\"episodes_per_s_envs1\": %.3f, \"episodes_per_s_envs2_scaled\": %.3f, "
                    "\"episodes_per_s_envs2_fixed\": %.3f, \"envs2_scaled_over_envs1\": %.3f, "
                    "\"envs2_fixed_over_envs1\": %.3f, \"sequences_per_s_envs1\": %.0f, "
                    "\"sequences_per_s_envs2_scaled\": %.0f, \"sequences_per_s_envs2_fixed\": %.0f, "
                    "\"updates_per_episode\": %d, \"episodes\": %d, \"threads\": %d, \"adapt_threads\": %s, "
                    "\"ranks\": %d}",
                    one.episodes_per_s, scaled.episodes_per_s, fixed.episodes_per_s,
                    scaled.episodes_per_s / one.episodes_per_s, fixed.episodes_per_s / one.episodes_per_s,
                    sequences_per_s(one), sequences_per_s(scaled), sequences_per_s(fixed),
                    config.rl.train.updates_per_episode, options->episodes, threads,
                    config.adapt_threads ? "true" : "false", ranks);
      if (options->json)
        std::cout << json << "\n";
      else
        std::cout << "envs 1: " << one.episodes_per_s << " episodes/s; envs 2, update_batch scaled: "
                  << scaled.episodes_per_s << " (" << scaled.episodes_per_s / one.episodes_per_s
                  << "x); envs 2, update_batch fixed: " << fixed.episodes_per_s << " ("
                  << fixed.episodes_per_s / one.episodes_per_s << "x, half the replayed sequences per episode)\n";
      return;
    }
    const int envs = config.rl.train.envs;
    const rl::AgentTrainSummary loop = time_loop(config, options->episodes, envs, config.rl.train.update_batch);
    const auto network = rl::network_for(config.rl, config.ae.model, config.sim.actions == "extended" ? 6 : 3);
    const int batch = config.rl.replay.batch_size * config.rl.train.batches_per_update();
    const double bare = bare_update_seconds(network, config.rl, batch, 50);
    const double bare_rate = 1.0 / bare;
    if (mpi::rank() != 0) return;  // every rank trained; rank 0 reports all of them
    char json[512];
    std::snprintf(json, sizeof json,
                  "{\"updates_per_s\": %.1f, \"episodes_per_s\": %.3f, \"bare_updates_per_s\": %.1f, "
                  "\"loop_over_bare\": %.3f, \"sequences_per_s\": %.0f, \"updates_per_episode\": %d, "
                  "\"episodes\": %d, \"envs\": %d, \"update_batch\": \"%s\", \"threads\": %d, "
                  "\"adapt_threads\": %s, \"ranks\": %d}",
                  loop.updates_per_s, loop.episodes_per_s, bare_rate, loop.updates_per_s / bare_rate,
                  sequences_per_s(loop), config.rl.train.updates_per_episode, options->episodes, envs,
                  config.rl.train.update_batch.c_str(), threads, config.adapt_threads ? "true" : "false", ranks);
    if (options->json)
      std::cout << json << "\n";
    else
      std::cout << "training loop: " << loop.updates_per_s << " updates/s, " << loop.episodes_per_s
                << " episodes/s (" << ranks << " rank(s), " << envs << " env(s) each); bare update: " << bare_rate
                << " updates/s (loop / bare = " << loop.updates_per_s / bare_rate << ")\n";
  });
}

}  // namespace hernav::app
