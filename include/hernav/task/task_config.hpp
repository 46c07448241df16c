// `task`: the navigation task's rules (thesis §3.1) — when an episode succeeds, what a collision
// does, when it times out, which goals it draws and how a step is rewarded. Older configs gave
// the first four under `sim` and the reward under `rl`; pipeline::load_config moves them here.
#pragma once
#include "hernav/core/config_schema.hpp"
#include "hernav/task/goal_split.hpp"
#include "hernav/task/reward_config.hpp"

namespace hernav::task {

struct TaskConfig {
  double success_distance = 0.36;      // an episode succeeds within this distance of its goal
  int max_steps = 200;                 // a time-out after this many steps (not a true end)
  bool collision_ends_episode = true;  // the thesis's rule; false: AI2-THOR's (the move fails)
  bool stop_action = false;            // the thesis's oracle stop; true: Habitat's STOP action
  GoalSplitConfig goal_split;          // held-out validation goals in every room
  RewardConfig reward;

  // The agent's actions: the simulator's, then STOP with stop_action (STOP's index: their count).
  int action_count(int simulator_actions) const { return simulator_actions + (stop_action ? 1 : 0); }

  template <class V>
  void visit(V& v) {
    v.field("success_distance", success_distance, "success within this distance of the goal (m)",
            config::Range{0.0, 100.0});
    v.field("max_steps", max_steps, "steps before a time-out", config::Range{1, 1000000});
    v.field("collision_ends_episode", collision_ends_episode,
            "true: a collision fails the episode (thesis); false: the move fails and the episode goes on");
    v.field("stop_action", stop_action,
            "false: an episode succeeds on entering the success distance (the thesis's \"oracle stop\"); true: "
            "the agent has one more action, STOP, and succeeds only by stopping within it (Habitat's PointNav rule)");
    v.section("goal_split", goal_split);
    v.section("reward", reward);
  }
};

}  // namespace hernav::task
