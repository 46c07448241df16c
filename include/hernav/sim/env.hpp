// The navigation task (thesis §3.1): from a random start cell and heading, reach a random goal
// cell. A collision ends the episode as a failure (the thesis's rule) or just fails the move
// (AI2-THOR's, with collision_ends_episode: false); a time-out ends it without a true end.
#pragma once
#include <Eigen/Core>

#include <memory>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/sim/frame_source.hpp"
#include "hernav/sim/goal_split.hpp"
#include "hernav/sim/render_thread.hpp"
#include "hernav/sim/scene_world.hpp"
#include "hernav/sim/sim_config.hpp"

namespace hernav::sim {

struct Observation {
  int scene = 0;  // index into the env's scene list
  int pose = 0;   // NavGrid pose index (cell * 4 + heading)
  int cell = 0;
  int heading = 0;
  Eigen::Vector2d position{0, 0};
  Eigen::Vector2d goal{0, 0};
  int goal_cell = 0;
  double distance = 0;  // to the goal, metres
};

struct StepResult {
  Observation observation;
  double previous_distance = 0;  // d_t; observation.distance is d_{t+1}
  bool moved = false;            // the pose changed (a turn or a successful translation)
  bool collided = false;         // a translation was blocked
  bool reached = false;          // within the success distance of the goal
  bool done = false;             // a true end: success, or a collision under the thesis's rule
  bool timed_out = false;        // max_steps reached without a true end (bootstraps)
  int steps = 0;                 // steps taken in this episode
  bool over() const { return done || timed_out; }
};

class Env {
 public:
  // Loads every scene of config.scenes. Frames are rendered only when asked for.
  explicit Env(const SimConfig& config);
  // Shares already-loaded scenes (several envs, or an env per scene list).
  Env(const SimConfig& config, std::vector<std::shared_ptr<const SceneWorld>> worlds);
  ~Env();

  // Starts an episode in a randomly drawn scene: random start pose and a goal cell of `goals`
  // (sim.goal_split), the goal farther than the success distance.
  Observation reset(Rng& rng, GoalSet goals = GoalSet::train);
  // Starts an episode at a given pose with a given goal cell (evaluation, tests).
  Observation reset_to(int scene, int pose, int goal_cell);
  StepResult step(Action action);

  // The current observation's camera frame (the pose cache hands back a stored view).
  FrameView frame();
  FrameSource& frames(int scene);

  int action_count() const { return action_count_; }
  int scene_count() const { return static_cast<int>(worlds_.size()); }
  const SceneWorld& world(int scene) const { return *worlds_[static_cast<std::size_t>(scene)]; }
  const std::vector<std::shared_ptr<const SceneWorld>>& worlds() const { return worlds_; }
  const Observation& observation() const { return observation_; }
  // The scene's goal cells, split into training and validation goals.
  const GoalCells& goal_cells(int scene) const { return goal_cells_[static_cast<std::size_t>(scene)]; }
  const SimConfig& config() const { return config_; }
  bool reached(double distance) const;

 private:
  Observation observe(int pose) const;

  SimConfig config_;
  std::vector<std::shared_ptr<const SceneWorld>> worlds_;
  std::vector<GoalCells> goal_cells_;  // per scene
  std::unique_ptr<GlContext> context_;  // made on the first frame request
  std::unique_ptr<RenderThread> helper_;  // a second display beside it, on llvmpipe (sim.render_threads)
  std::vector<std::unique_ptr<FrameSource>> frame_sources_;
  int action_count_;
  Observation observation_;
  int steps_ = 0;
  bool over_ = true;
};

}  // namespace hernav::sim
