// The `rl:` section of a config: the agent's inputs, network, update, replay, HER, exploration,
// training loop and evaluation (the reward is the task's, task.reward).
#pragma once
#include "hernav/core/config_schema.hpp"
#include "hernav/rl/epsilon_config.hpp"
#include "hernav/rl/her_config.hpp"
#include "hernav/rl/network_config.hpp"
#include "hernav/rl/replay_config.hpp"
#include "hernav/rl/train_config.hpp"
#include "hernav/task/depth_strip.hpp"
#include "hernav/task/observation.hpp"

namespace hernav::rl {

// rl.inputs (table A.2): the latent code and the agent's position, or the latent code only; or,
// as a reference of what vision adds, the position without the image (the code's inputs are zeros).
enum class AgentInputs { images_and_positions, images_only, blind };
constexpr auto enum_names(AgentInputs) {
  return config::names<AgentInputs>({{AgentInputs::images_and_positions, "images_and_positions"},
                                     {AgentInputs::images_only, "images_only"},
                                     {AgentInputs::blind, "blind"}});
}

struct RlConfig {
  AgentInputs inputs = AgentInputs::images_and_positions;  // table A.2: latent + position, or latent only
  task::GoalFrame goal_frame = task::GoalFrame::world;     // the thesis's absolute goal, or PointNav's compass
  bool oracle = false;                                     // blocked moves masked out of every choice
  task::DepthStripConfig depth_strip;                      // pooled depth after the image code (off: 0 columns)
  bool visit_memory = false;                               // the episode's visits of the cell and its neighbours
  bool map_way = false;                                    // the next move on the shortest way over the depth map
  NetworkConfig network;
  UpdateConfig update;
  ReplayConfig replay;
  HerConfig her;
  EpsilonConfig epsilon;
  TrainLoopConfig train;
  EvalConfig eval;

  bool positions() const { return inputs != AgentInputs::images_only; }
  bool images() const { return inputs != AgentInputs::blind; }

  template <class V>
  void visit(V& v) {
    v.field("inputs", inputs,
            "what the LSTM sees besides goal and previous action: images_and_positions, images_only or blind (the "
            "position without the image: a reference)");
    v.field("oracle", oracle,
            "mask the moves that would collide, in training and evaluation (a reference: perfect obstacle perception)");
    v.field("goal_frame", goal_frame,
            "the goal as world (x, z) (thesis) or in the agent's frame: distance, sin/cos of its bearing and of the "
            "heading (PointNav's GPS + compass)");
    v.section("depth_strip", depth_strip);
    v.field("visit_memory", visit_memory,
            "give the agent how often this episode was in its cell before and entered each neighbouring cell (ahead, "
            "right, behind, left), each capped at 3: a memory of where it has been, to leave loops");
    v.field("map_way", map_way,
            "give the agent the next move on the shortest way to the goal over a map of the moves this episode's depth "
            "images showed blocked or that collided (ahead, right, behind, left, or none known); turns on "
            "sim.camera.depth");
    v.section("network", network);
    v.section("update", update);
    v.section("replay", replay);
    v.section("her", her);
    v.section("epsilon", epsilon);
    v.section("train", train);
    v.section("eval", eval);
  }
};

}  // namespace hernav::rl
