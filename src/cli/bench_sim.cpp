// `hernav bench sim [--scene S] [--json]`: environment steps per second with live rendering
// and with the pose cache, at the configured camera size (pipeline/bench_sim.hpp measures).
#include <iostream>

#include "hernav/cli/cli.hpp"
#include "hernav/pipeline/bench_sim.hpp"

namespace hernav::cli {

void add_bench_sim(CLI::App& bench) {
  struct Options {
    ConfigOptions config;
    pipeline::SimBenchOptions bench;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = bench.add_subcommand("sim", "environment steps/s, live rendering vs the pose cache");
  add_config_options(*command, options->config, /*with_run_dir=*/false);
  command->add_option("--scene", options->bench.scene, "scene.yaml to measure (default: the config's first scene)")
      ->check(CLI::ExistingFile);
  command->add_option("--seconds", options->bench.seconds, "time spent on each measurement")
      ->check(CLI::Range(0.1, 600.0));
  command->add_flag("--json", options->json, "print one JSON object");
  command->callback([options] {
    const pipeline::SimBenchResult r = pipeline::bench_sim(options->config.load(), options->bench);
    if (options->json) {
      std::cout << pipeline::to_json(r).str() << "\n";
    } else {
      std::cout << "live rendering: " << static_cast<long>(r.live_steps_per_s) << " steps/s\n"
                << "live frames:    " << static_cast<long>(r.live_frames_per_s) << " /s one at a time, "
                << static_cast<long>(r.live_frames_in_flight_per_s) << " /s with " << r.kInFlight << " in flight\n"
                << "live frames:    " << static_cast<long>(r.live_frames_batch_per_s) << " /s " << r.kBatch
                << " at a time on " << r.displays << (r.displays == 1 ? " display, " : " displays, ")
                << static_cast<long>(r.live_frames_batch_one_display_per_s) << " /s on one (sim.render_threads=1)\n"
                << "pose cache:     " << static_cast<long>(r.cached_steps_per_s) << " steps/s (filled " << r.poses
                << " poses in " << r.cache_fill_s << " s)\n";
    }
  });
}

}  // namespace hernav::cli
