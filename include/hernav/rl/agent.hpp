// The acting side of the DRQN: carries the LSTM state through an episode and picks ε-greedy
// actions from the online network's Q-values, one step at a time.
#pragma once
#include <functional>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/rl/drqn_network.hpp"
#include "hernav/rl/episode.hpp"
#include "hernav/rl/observation.hpp"
#include "hernav/rl/replay.hpp"
#include "hernav/sim/env.hpp"

namespace hernav::rl {

class Agent {
 public:
  Agent(DrqnNetwork& network, const ObservationLayout& layout, const LatentTable& latents);

  // Zeroes the LSTM state; `previous_action` is the random previous action of algorithm 5.
  void begin_episode(int previous_action);
  // Feeds the observation through the network (always, so the state follows the episode) and
  // returns a random action with probability ε, else the greedy one.
  int act(const sim::Observation& observation, double epsilon, Rng& rng);
  const std::vector<float>& q_values() const { return q_; }
  // The LSTM state the next act() starts from.
  const nn::Tensor<float>& h() const { return h_; }
  const nn::Tensor<float>& c() const { return c_; }

 private:
  DrqnNetwork& network_;
  ObservationLayout layout_;
  const LatentTable& latents_;
  nn::Tensor<float> x_, h_, c_;
  std::vector<float> q_;
  int previous_action_ = 0;
};

// What one episode did, for metrics and figures.
struct EpisodeOutcome {
  int scene = 0;
  int start_pose = 0;
  int goal_cell = 0;
  std::vector<int> poses;    // every pose visited, the start first
  std::vector<int> actions;  // the action taken at each step
  bool success = false;
  bool collision = false;  // the episode ended in (or under AI2-THOR rules, saw) a collision
  bool timeout = false;
  int steps = 0;
  double episode_return = 0;  // sum of rewards under the episode's own goal
  double path_m = 0;          // metres actually moved
};

// Runs one episode from the env's current reset; fills `lived` (for the replay) when given, with
// the LSTM state before each step when `store_state`.
EpisodeOutcome run_episode(sim::Env& env, Agent& agent, double epsilon, Rng& rng, const TaskRules& rules,
                           Episode* lived, const std::function<void()>& after_step = {}, bool store_state = false);

}  // namespace hernav::rl
