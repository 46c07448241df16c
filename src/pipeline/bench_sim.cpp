#include "hernav/pipeline/bench_sim.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "hernav/core/error.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/rng.hpp"
#include "hernav/sim/scene_world.hpp"
#include "hernav/task/nav_task.hpp"

namespace hernav::pipeline {
namespace {

// Random actions for `seconds`, a new episode after each end; returns steps per second.
double steps_per_second(task::NavTask& episodes, Rng& rng, double seconds, std::uint64_t& checksum) {
  using clock = std::chrono::steady_clock;
  episodes.reset(rng);
  std::int64_t steps = 0;
  const auto began = clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int k = 0; k < 64; ++k) {
      const auto result = episodes.step(static_cast<int>(rng.below(static_cast<std::uint64_t>(episodes.action_count()))));
      const sim::FrameView frame = episodes.sim().frame();
      checksum += frame.rgb[frame.bytes() / 2];  // keeps the frame from being optimised away
      ++steps;
      if (result.over()) episodes.reset(rng);
    }
    elapsed = std::chrono::duration<double>(clock::now() - began).count();
  }
  return static_cast<double>(steps) / elapsed;
}

// Live frames of random poses, `batch` asked for at a time (FrameSource::frames); frames per second.
double frames_per_second(sim::FrameSource& frames, int poses, int batch, Rng& rng, double seconds,
                         std::uint64_t& checksum) {
  using clock = std::chrono::steady_clock;
  std::int64_t count = 0;
  const auto began = clock::now();
  double elapsed = 0;
  std::vector<int> asked(static_cast<std::size_t>(batch));
  while (elapsed < seconds) {
    for (int k = 0; k < 64; k += batch) {
      for (int& pose : asked) pose = static_cast<int>(rng.below(static_cast<std::uint64_t>(poses)));
      for (const sim::FrameView& frame : frames.frames(asked)) checksum += frame.rgb[frame.bytes() / 2];
      count += batch;
    }
    elapsed = std::chrono::duration<double>(clock::now() - began).count();
  }
  return static_cast<double>(count) / elapsed;
}

}  // namespace

SimBenchResult bench_sim(Config config, const SimBenchOptions& options) {
  if (!options.scene.empty()) config.sim.scenes = {config::Path{std::filesystem::absolute(options.scene).string()}};
  if (config.sim.scenes.empty()) fail("bench sim: no scene (give --scene or sim.scenes)");
  config.sim.scenes.resize(1);
  const auto world = sim::load_scene_world(config.sim.scenes[0].path(), config.sim);
  Rng rng(static_cast<std::uint64_t>(config.seed));
  std::uint64_t checksum = 0;

  SimBenchResult r;
  r.scene = world->scene.name;
  r.width = config.sim.camera.width;
  r.height = config.sim.camera.height;
  r.triangles = world->scene.rendered_triangle_count();
  r.reachable_cells = world->grid->cell_count();
  r.poses = world->grid->pose_count();
  log::info("bench sim: ", r.scene, ", ", r.reachable_cells, " cells, ", r.triangles, " triangles, ", r.width, "x",
            r.height);

  sim::SimConfig live_config = config.sim;
  live_config.pose_cache = false;
  task::NavTask live_episodes(live_config, config.task, {world});
  sim::Env& live = live_episodes.sim();
  r.live_steps_per_s = steps_per_second(live_episodes, rng, options.seconds, checksum);
  r.live_frames_per_s = frames_per_second(live.frames(0), r.poses, 1, rng, options.seconds, checksum);
  r.live_frames_in_flight_per_s =
      frames_per_second(live.frames(0), r.poses, SimBenchResult::kInFlight, rng, options.seconds, checksum);
  r.displays = live.frames(0).has_helper() ? 2 : 1;
  sim::SimConfig one_display_config = live_config;
  one_display_config.render_threads = 1;
  sim::Env one_display(one_display_config, {world});
  for (int half = 0; half < 2; ++half) {
    r.live_frames_batch_per_s +=
        frames_per_second(live.frames(0), r.poses, SimBenchResult::kBatch, rng, options.seconds / 2, checksum) / 2;
    r.live_frames_batch_one_display_per_s +=
        frames_per_second(one_display.frames(0), r.poses, SimBenchResult::kBatch, rng, options.seconds / 2, checksum) / 2;
  }

  sim::SimConfig cached_config = config.sim;
  cached_config.pose_cache = true;
  task::NavTask cached(cached_config, config.task, {world});
  const auto fill_began = std::chrono::steady_clock::now();
  cached.sim().frames(0).fill_cache();
  r.cache_fill_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - fill_began).count();
  r.cached_steps_per_s = steps_per_second(cached, rng, options.seconds, checksum);
  log::debug("frame checksum ", checksum);
  return r;
}

JsonObject to_json(const SimBenchResult& r) {
  JsonObject json;
  json.add("live_steps_per_s", r.live_steps_per_s)
      .add("cached_steps_per_s", r.cached_steps_per_s)
      .add("live_frames_per_s", r.live_frames_per_s)
      .add("live_frames_in_flight_per_s", r.live_frames_in_flight_per_s)
      .add("frames_in_flight", SimBenchResult::kInFlight)
      .add("live_frames_batch_per_s", r.live_frames_batch_per_s)
      .add("live_frames_batch_one_display_per_s", r.live_frames_batch_one_display_per_s)
      .add("frames_in_batch", SimBenchResult::kBatch)
      .add("displays", r.displays)
      .add("cache_fill_s", r.cache_fill_s)
      .add("width", r.width)
      .add("height", r.height)
      .add("triangles", r.triangles)
      .add("reachable_cells", r.reachable_cells)
      .add("scene", r.scene);
  return json;
}

}  // namespace hernav::pipeline
