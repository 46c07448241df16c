// The navigation task as the Python package steps it, below the bindings: a config's scenes,
// rewards and ends (the same functions the trainer uses), each episode's bookkeeping, and
// optionally the frozen encoder's code of every pose in place of pixels. A Task holds what
// several environments share (the loaded scenes, one renderer and its pose cache, the codes);
// a TaskEnv is one stream of episodes over it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/pipeline/config.hpp"
#include "hernav/rl/latent_cache.hpp"
#include "hernav/rl/observation.hpp"
#include "hernav/sim/env.hpp"

namespace hernav::python {

// The config a run folder ran with (its config.resolved.yaml), and the folder's encoder.
pipeline::Config run_config(const std::filesystem::path& run_dir);
std::filesystem::path run_encoder(const pipeline::Config& config, const std::filesystem::path& run_dir);

class Task {
 public:
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;
  // `config_file` empty: the bundled default. `latents_from`, a run folder: observations carry its
  // frozen encoder's code of each pose (standardised over the task's poses when `standardize`),
  // encoded once here, instead of pixels.
  Task(const std::string& config_file, const std::vector<std::string>& overrides,
       const std::filesystem::path& latents_from = {}, bool standardize = true);

  const pipeline::Config& config() const { return config_; }
  sim::Env& frames() { return *frames_; }
  // Renders every pose of every scene into the pose cache now (no-op without the cache).
  void fill_pose_cache();
  const std::vector<std::shared_ptr<const sim::SceneWorld>>& worlds() const { return frames_->worlds(); }
  bool has_latents() const { return latents_ != nullptr; }
  int latent_size() const { return latents_ ? latents_->dim() : 0; }
  const float* latent(int scene, int pose) const { return latents_->code(scene, pose); }
  // Per dimension, the smallest and largest code of any pose (every observation lies within).
  const std::vector<float>& latent_low() const { return latent_low_; }
  const std::vector<float>& latent_high() const { return latent_high_; }
  int action_count() const { return frames_->action_count(); }
  // The smallest and largest x and z of any reachable cell of any scene (observation bounds).
  Eigen::Vector2d low() const { return low_; }
  Eigen::Vector2d high() const { return high_; }
  // The reward of a step (rl.reward, thesis eq. 3.2 or 3.3) towards `goal`.
  double reward(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const Eigen::Vector2d& goal,
                bool collided) const;

 private:
  pipeline::Config config_;
  std::unique_ptr<sim::Env> frames_;  // owns the scenes, the GL context and the pose cache
  std::unique_ptr<rl::LatentTable> latents_;
  Eigen::Vector2d low_, high_;
  std::vector<float> latent_low_, latent_high_;
};

struct StepOutcome {
  double reward = 0;
  bool terminated = false;  // a true end: success, or a collision under the thesis's rule
  bool truncated = false;   // sim.max_steps reached without a true end
  bool collided = false;
  bool reached = false;
};

class TaskEnv {
 public:
  TaskEnv(const TaskEnv&) = delete;
  TaskEnv& operator=(const TaskEnv&) = delete;
  explicit TaskEnv(std::shared_ptr<Task> task);

  // A new episode: the stream reseeded when `seed` is given; at `start_pose` towards `goal_cell`
  // of `scene` when those are given (>= 0), else drawn, the goal from `goals` (train, validation
  // or any: sim.goal_split). The previous action is drawn at random, as in the thesis's algorithm 5.
  void reset(std::optional<std::uint64_t> seed, int scene = -1, int start_pose = -1, int goal_cell = -1,
             const std::string& goals = "train");
  // An Error for an action out of range, or a step after the episode ended.
  StepOutcome step(int action);

  const sim::Observation& observation() const { return env_.observation(); }
  Eigen::Vector2d previous_position() const { return previous_position_; }
  int previous_action() const { return previous_action_; }
  int steps() const { return steps_; }
  bool started() const { return started_; }
  bool over() const { return over_; }
  // Metres of the shortest way from this episode's start to within the success distance (SPL).
  double shortest_path_m() const { return shortest_m_; }
  // The current pose's frame (a view into the pose cache, or the renderer's buffer until the next frame).
  sim::FrameView frame();
  const float* latent() const;
  Task& task() { return *task_; }

 private:
  std::shared_ptr<Task> task_;
  sim::Env env_;
  Rng rng_;
  Eigen::Vector2d previous_position_{0, 0};
  int previous_action_ = 0;
  int steps_ = 0;
  double shortest_m_ = 0;
  bool started_ = false, over_ = true;
};

}  // namespace hernav::python
