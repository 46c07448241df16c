// `hernav bench sim [--scene S] [--json]`: environment steps per second with live rendering
// and with the pose cache, at the configured camera size.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "hernav/app/cli.hpp"
#include "hernav/core/log.hpp"
#include "hernav/sim/env.hpp"

namespace hernav::app {
namespace {

// Random actions for `seconds`, resetting at episode ends; returns steps per second.
double steps_per_second(sim::Env& env, Rng& rng, double seconds, std::uint64_t& checksum) {
  using clock = std::chrono::steady_clock;
  env.reset(rng);
  std::int64_t steps = 0;
  const auto began = clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int k = 0; k < 64; ++k) {
      const auto result = env.step(static_cast<sim::Action>(rng.below(static_cast<std::uint64_t>(env.action_count()))));
      const sim::FrameView frame = env.frame();
      checksum += frame.rgb[frame.bytes() / 2];  // keeps the frame from being optimised away
      ++steps;
      if (result.over()) env.reset(rng);
    }
    elapsed = std::chrono::duration<double>(clock::now() - began).count();
  }
  return static_cast<double>(steps) / elapsed;
}

}  // namespace

void add_bench_sim(CLI::App& bench) {
  struct Options {
    ConfigOptions config;
    std::string scene;
    double seconds = 3.0;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = bench.add_subcommand("sim", "environment steps/s, live rendering vs the pose cache");
  add_config_options(*command, options->config, /*with_run_dir=*/false);
  command->add_option("--scene", options->scene, "scene.yaml to measure (default: the config's first scene)")
      ->check(CLI::ExistingFile);
  command->add_option("--seconds", options->seconds, "time spent on each measurement")->check(CLI::Range(0.1, 600.0));
  command->add_flag("--json", options->json, "print one JSON object");
  command->callback([options] {
    Config config = options->config.load();
    if (!options->scene.empty()) config.sim.scenes = {config::Path{std::filesystem::absolute(options->scene).string()}};
    if (config.sim.scenes.empty()) fail("bench sim: no scene (give --scene or sim.scenes)");
    config.sim.scenes.resize(1);
    const auto world = sim::load_scene_world(config.sim.scenes[0].path(), config.sim);
    Rng rng(static_cast<std::uint64_t>(config.seed));
    std::uint64_t checksum = 0;

    sim::SimConfig live_config = config.sim;
    live_config.pose_cache = false;
    sim::Env live(live_config, {world});
    log::info("bench sim: ", world->scene.name, ", ", world->grid->cell_count(), " cells, ",
              world->scene.rendered_triangle_count(), " triangles, ", config.sim.camera.width, "x",
              config.sim.camera.height);
    const double live_rate = steps_per_second(live, rng, options->seconds, checksum);

    sim::SimConfig cached_config = config.sim;
    cached_config.pose_cache = true;
    sim::Env cached(cached_config, {world});
    const auto fill_began = std::chrono::steady_clock::now();
    cached.frames(0).fill_cache();
    const double fill_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - fill_began).count();
    const double cached_rate = steps_per_second(cached, rng, options->seconds, checksum);

    char json[512];
    std::snprintf(json, sizeof json,
                  "{\"live_steps_per_s\": %.1f, \"cached_steps_per_s\": %.1f, \"cache_fill_s\": %.3f, "
                  "\"width\": %d, \"height\": %d, \"triangles\": %zu, \"reachable_cells\": %d, \"scene\": \"%s\"}",
                  live_rate, cached_rate, fill_s, config.sim.camera.width, config.sim.camera.height,
                  world->scene.rendered_triangle_count(), world->grid->cell_count(), world->scene.name.c_str());
    log::debug("frame checksum ", checksum);
    if (options->json) {
      std::cout << json << "\n";
    } else {
      std::cout << "live rendering: " << static_cast<long>(live_rate) << " steps/s\n"
                << "pose cache:     " << static_cast<long>(cached_rate) << " steps/s (filled " << world->grid->pose_count()
                << " poses in " << fill_s << " s)\n";
    }
  });
}

}  // namespace hernav::app
