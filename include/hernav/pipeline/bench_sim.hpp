// `hernav bench sim`: environment steps per second with live rendering and with the pose cache,
// at the configured camera size, on one scene (random actions, resetting at episode ends).
#pragma once
#include <cstddef>
#include <string>

#include "hernav/core/json_writer.hpp"
#include "hernav/pipeline/config.hpp"

namespace hernav::pipeline {

struct SimBenchOptions {
  std::string scene;     // scene.yaml to measure; empty: the config's first scene
  double seconds = 3.0;  // time spent on each measurement
};

struct SimBenchResult {
  std::string scene;  // its name
  int width = 0;
  int height = 0;
  std::size_t triangles = 0;  // rendered
  int reachable_cells = 0;
  int poses = 0;  // the pose cache's frames: cells x headings
  double live_steps_per_s = 0;
  double cached_steps_per_s = 0;
  // Live frames of random poses without the env's steps: one at a time, and kInFlight drawn
  // before any is read (FrameSource::frames, as hernav.VectorEnv asks for them).
  static constexpr int kInFlight = 16;
  double live_frames_per_s = 0;
  double live_frames_in_flight_per_s = 0;
  // kBatch asked for at once (as hernav.VectorEnv(64) asks), on the displays the config gives
  // (sim.render_threads) and on one display, in alternating halves of the same seconds.
  static constexpr int kBatch = 64;
  int displays = 1;  // that draw a batch here: 2 where llvmpipe's second display opened
  double live_frames_batch_per_s = 0;
  double live_frames_batch_one_display_per_s = 0;
  double cache_fill_s = 0;  // rendering every pose into the cache
};

SimBenchResult bench_sim(Config config, const SimBenchOptions& options);

// {"live_steps_per_s": ..., "cached_steps_per_s": ..., "live_frames_per_s": ...,
//  "live_frames_in_flight_per_s": ..., "frames_in_flight": ..., "live_frames_batch_per_s": ...,
//  "live_frames_batch_one_display_per_s": ..., "frames_in_batch": ..., "displays": ..., "cache_fill_s": ...,
//  "width": ..., "height": ...,
//  "triangles": ..., "reachable_cells": ..., "scene": ...}
JsonObject to_json(const SimBenchResult& result);

}  // namespace hernav::pipeline
