// The navigation task as the Python package holds it, below the bindings. A Task holds what
// several environments share: a config's loaded scenes, one renderer with its pose cache, the
// task's rules (for compute_reward) and, optionally, the frozen encoder's code of every pose in
// place of pixels. A TaskEnv is one stream of episodes over it: a task::NavTask (the episode's
// rules and record, as the trainer has them) and the stream's random numbers.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/pipeline/config.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/task/nav_task.hpp"
#include "hernav/task/observation.hpp"

namespace hernav::python {

// The config a run folder ran with (its resolved config), and the folder's encoder.
pipeline::Config run_config(const std::filesystem::path& run_dir);
std::filesystem::path run_encoder(const pipeline::Config& config, const std::filesystem::path& run_dir);

class Task {
 public:
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;
  // How the codes of latents_from reach the observations: as the encoder gives them, standardised
  // over this task's poses, or as the run's trained agent sees them (its checkpoint's transform,
  // fitted over its training poses, so a peer gets the agent's own inputs in any rooms).
  enum class Codes { raw, standardized, agent };
  // `config_file` empty: the bundled default. `latents_from`, a run folder: observations carry its
  // frozen encoder's code of each pose (then the run agent's depth strip, when it has one),
  // encoded once here (or read from the run's rl.train.latent_cache), instead of pixels.
  Task(const std::string& config_file, const std::vector<std::string>& overrides,
       const std::filesystem::path& latents_from = {}, Codes codes = Codes::standardized);

  const pipeline::Config& config() const { return config_; }
  sim::Env& frames() { return *frames_; }
  // Renders every pose of every scene into the pose cache now (no-op without the cache).
  void fill_pose_cache();
  const std::vector<std::shared_ptr<const sim::SceneWorld>>& worlds() const { return frames_->worlds(); }
  bool has_latents() const { return latents_ != nullptr; }
  int latent_size() const { return latents_ ? latents_->dim() : 0; }
  const float* latent(int scene, int pose) const { return latents_->code(scene, pose); }
  const task::LatentTable& latents() const { return *latents_; }
  // Whether the latents_from run's agent has the map's way (rl.map_way): its closed moves are here.
  bool has_way() const { return latents_ && latents_->has_closed_moves(); }
  // Per dimension, the smallest and largest code of any pose (every observation lies within).
  const std::vector<float>& latent_low() const { return latent_low_; }
  const std::vector<float>& latent_high() const { return latent_high_; }
  // The simulator's actions, then STOP with task.stop_action (as task::NavTask counts them).
  int action_count() const { return config_.task.action_count(frames_->action_count()); }
  // The smallest and largest x and z of any reachable cell of any scene (observation bounds).
  Eigen::Vector2d low() const { return low_; }
  Eigen::Vector2d high() const { return high_; }
  const task::TaskRules& rules() const { return rules_; }

 private:
  pipeline::Config config_;
  std::unique_ptr<sim::Env> frames_;  // owns the scenes, the GL context and the pose cache
  task::TaskRules rules_;
  std::unique_ptr<task::LatentTable> latents_;
  Eigen::Vector2d low_, high_;
  std::vector<float> latent_low_, latent_high_;
};

class TaskEnv {
 public:
  TaskEnv(const TaskEnv&) = delete;
  TaskEnv& operator=(const TaskEnv&) = delete;
  explicit TaskEnv(std::shared_ptr<Task> task);

  // A new episode: the stream reseeded when `seed` is given; at `start_pose` towards `goal_cell`
  // of `scene` when those are given (>= 0), else drawn, the goal from `goals` (train, validation
  // or any: task.goal_split). The previous action is `previous_action` when given with them, else
  // drawn at random, as in the thesis's algorithm 5.
  void reset(std::optional<std::uint64_t> seed, int scene = -1, int start_pose = -1, int goal_cell = -1,
             const std::string& goals = "train", int previous_action = -1);
  task::TaskStep step(int action) { return episodes_.step(action); }

  const task::NavTask& episodes() const { return episodes_; }
  const task::TaskState& state() const { return episodes_.state(); }
  // The current pose's frame (a view into the pose cache, or the renderer's buffer until the next frame).
  sim::FrameView frame();
  const float* latent() const;
  // The map's way now (task::kWayInputs floats), as the latents_from run's agent sees it.
  void way(float* out) const;
  Task& task() { return *task_; }

 private:
  std::shared_ptr<Task> task_;
  task::NavTask episodes_;
  Rng rng_;
};

}  // namespace hernav::python
