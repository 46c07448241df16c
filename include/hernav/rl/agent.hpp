// The acting side of the DRQN: carries the LSTM state through an episode and picks ε-greedy
// actions from the online network's Q-values, one step at a time.
#pragma once
#include <functional>
#include <memory>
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

// The acting side for several environments at once: one LSTM state per environment (row) and one
// forward pass of batch N per step for all of them.
class BatchAgent {
 public:
  BatchAgent(DrqnNetwork& network, const ObservationLayout& layout, const LatentTable& latents, int count);

  int count() const { return count_; }
  void begin_episode(int row, int previous_action);
  // Writes row's input; rows are independent, so worker threads may fill different rows at once.
  void observe(int row, const sim::Observation& observation);
  // Q-values of every row from its input and state; the state moves on.
  void forward();
  // ε-greedy over row's Q-values; row's previous action becomes the choice (thread-safe per row).
  int choose(int row, double epsilon, Rng& rng);
  const float* h(int row) const { return h_.data() + static_cast<std::size_t>(row) * hidden_; }
  const float* c(int row) const { return c_.data() + static_cast<std::size_t>(row) * hidden_; }
  int hidden() const { return hidden_; }

 private:
  DrqnNetwork& network_;
  ObservationLayout layout_;
  const LatentTable& latents_;
  int count_, hidden_;
  nn::Tensor<float> x_, h_, c_, q_;
  std::vector<int> previous_action_;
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

// One episode in each of the first `count` envs (agent rows 0..count-1) from their current
// resets, stepped in lockstep: one batched forward pass per step, the per-env work (inputs,
// ε-greedy choice, env step, records) on worker threads. Env i draws only from rngs[i], so the
// result does not depend on the thread count. Fills lived[i] when `lived` is given.
std::vector<EpisodeOutcome> run_episodes(std::vector<std::unique_ptr<sim::Env>>& envs, int count, BatchAgent& agent, double epsilon,
                                         std::vector<Rng>& rngs, const TaskRules& rules, std::vector<Episode>* lived,
                                         bool store_state = false);

}  // namespace hernav::rl
