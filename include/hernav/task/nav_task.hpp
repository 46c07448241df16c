// One stream of navigation episodes (thesis §3.1) over the simulator: it draws an episode's
// start and goal, steps it, judges success, collision and time-out by the task's rules, scores
// each step, keeps the episode's record and writes the agent's input. Training, evaluation,
// `collect`'s random walks and the Python package all run their episodes through this class.
#pragma once
#include <Eigen/Core>

#include <memory>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/task/episode.hpp"
#include "hernav/task/goal_split.hpp"
#include "hernav/task/observation.hpp"
#include "hernav/task/rules.hpp"
#include "hernav/task/way_map.hpp"

namespace hernav::task {

// Where the episode stands: the agent's pose, its goal, and what the agent's input carries.
struct TaskState {
  sim::AgentState agent;
  int goal_cell = 0;
  Eigen::Vector2d goal{0, 0};
  double distance = 0;  // to the goal, by the rules' distance
  Eigen::Vector2d previous_position{0, 0};  // before the last step (the start, before the first)
  int previous_action = 0;
  int steps = 0;
};

// What one step did.
struct TaskStep {
  double reward = 0;
  bool terminated = false;  // a true end: success, or a collision under the thesis's rule
  bool truncated = false;   // task.max_steps reached without a true end (bootstraps)
  bool collided = false;    // the move was blocked
  bool reached = false;     // a success: within the success distance (with task.stop_action, by STOP)
  bool moved = false;       // the pose changed
  bool over() const { return terminated || truncated; }
};

class NavTask {
 public:
  // Loads every scene of sim.scenes, or shares scenes already loaded.
  NavTask(const sim::SimConfig& sim, const TaskConfig& config);
  NavTask(const sim::SimConfig& sim, const TaskConfig& config, std::vector<std::shared_ptr<const sim::SceneWorld>> worlds);

  // A random episode: a room, a start cell and a goal cell of `goals` farther apart than the
  // success distance, and a start heading.
  EpisodeSpec draw(Rng& rng, GoalSet goals) const;
  // The episode of room `scene` from `start_pose` towards `goal_cell`.
  EpisodeSpec episode(int scene, int start_pose, int goal_cell, int previous_action = 0) const;
  // Starts `episode`; the agent's first input carries its previous_action.
  void begin(const EpisodeSpec& episode);
  // draw(rng, goals), then the random previous action of the thesis's algorithm 5 from rng.
  void reset(Rng& rng, GoalSet goals = GoalSet::train);
  // One action of the action set (an Error for any other, or when no episode is running).
  TaskStep step(int action);

  const TaskState& state() const { return state_; }
  const EpisodeRecord& record() const { return record_; }
  bool started() const { return started_; }
  bool over() const { return over_; }
  // The agent's input now (layout.size() floats): the pose's code from `latents`, the position,
  // the goal and the previous action (and the visit memory and the map's way when the layout has them).
  void observe(const ObservationLayout& layout, const LatentTable& latents, float* out) const;
  // The map's way now (kWayInputs floats, way_map.hpp), from `latents`' closed moves: what observe
  // writes for it, on a grid of `cell_m` towards the cells within `success_m` of the goal.
  void write_way(const LatentTable& latents, float cell_m, float success_m, float* out) const;

  sim::Env& sim() { return env_; }
  const sim::Env& sim() const { return env_; }
  const TaskRules& rules() const { return rules_; }
  const TaskConfig& config() const { return rules_.config(); }
  const GoalCells& goal_cells(int scene) const { return goal_cells_[static_cast<std::size_t>(scene)]; }
  // The simulator's actions, then STOP with task.stop_action (rules().is_stop says which).
  int action_count() const { return config().action_count(env_.action_count()); }
  int scene_count() const { return env_.scene_count(); }

 private:
  void set_up();  // goal split, and the geodesic fields when the reward asks for them
  sim::Env env_;
  TaskRules rules_;
  std::vector<GoalCells> goal_cells_;  // per scene
  TaskState state_;
  EpisodeRecord record_;
  bool started_ = false, over_ = true;
  // The map's way, built as observe() is called: the poses of record_ it has seen.
  mutable WayMap way_map_;
  mutable std::size_t way_seen_ = 0;
};

}  // namespace hernav::task
