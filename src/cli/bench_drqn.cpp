// `hernav bench drqn [config] [--episodes N] [--compare-envs] [--json]`: the training loop's
// updates/s and episodes/s beside the bare update rate of the same network, or with
// --compare-envs rl.train.envs 1, then 2 with each update_batch, back to back
// (pipeline/bench_drqn.hpp measures). Under mpirun every rank trains and rank 0 reports the
// episodes of all ranks per second (docs/scaling.md).
#include <iostream>

#include "hernav/cli/cli.hpp"
#include "hernav/core/mpi.hpp"
#include "hernav/pipeline/bench_drqn.hpp"

namespace hernav::cli {

void add_bench_drqn(CLI::App& bench) {
  struct Options {
    ConfigOptions config;
    pipeline::DrqnBenchOptions bench;
    bool json = false;
    bool compare_envs = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = bench.add_subcommand("drqn", "training-loop updates/s and episodes/s against the bare update rate");
  add_config_options(*command, options->config, /*with_run_dir=*/false);
  command->add_option("--episodes", options->bench.episodes, "training episodes to time")->check(CLI::Range(2, 100000));
  command->add_flag("--json", options->json, "print one JSON object");
  command->add_flag("--compare-envs", options->compare_envs,
                    "time rl.train.envs 1, then 2 with update_batch scaled and fixed, back to back, and print "
                    "the ratios of their episodes/s");
  command->callback([options] {
    const Config config = options->config.load();
    if (options->compare_envs) {
      const pipeline::EnvsBenchResult r = pipeline::bench_drqn_envs(config, options->bench);
      if (mpi::rank() != 0) return;  // every rank trained; rank 0 reports all of them
      if (options->json)
        std::cout << pipeline::to_json(r).str() << "\n";
      else
        std::cout << "envs 1: " << r.envs1.episodes_per_s << " episodes/s; envs 2, update_batch scaled: "
                  << r.envs2_scaled.episodes_per_s << " (" << r.scaled_over_envs1()
                  << "x); envs 2, update_batch fixed: " << r.envs2_fixed.episodes_per_s << " ("
                  << r.fixed_over_envs1() << "x, half the replayed sequences per episode)\n";
      return;
    }
    const pipeline::DrqnBenchResult r = pipeline::bench_drqn(config, options->bench);
    if (mpi::rank() != 0) return;
    if (options->json)
      std::cout << pipeline::to_json(r).str() << "\n";
    else
      std::cout << "training loop: " << r.updates_per_s << " updates/s, " << r.episodes_per_s << " episodes/s ("
                << r.ranks << " rank(s), " << r.envs << " env(s) each); bare update: " << r.bare_updates_per_s
                << " updates/s (loop / bare = " << r.loop_over_bare() << ")\n";
  });
}

}  // namespace hernav::cli
