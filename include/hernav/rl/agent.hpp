// The acting side of the DRQN: one LSTM state per environment (a row) carried through its
// episode, one forward pass of the online network per step for all rows together, and an
// ε-greedy choice per row. One environment is the count-1 case.
#pragma once
#include <functional>
#include <span>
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
  Agent(DrqnNetwork& network, const ObservationLayout& layout, const LatentTable& latents, int count = 1);

  int count() const { return count_; }
  // Zeroes row's LSTM state; `previous_action` is the random previous action of algorithm 5.
  void begin_episode(int row, int previous_action);
  // Writes row's input; rows are independent, so worker threads may fill different rows at once.
  void observe(int row, const sim::Observation& observation);
  // Q-values of every row from its input and state; the state moves on (always, so it follows
  // the episode whatever is chosen).
  void forward();
  // ε-greedy over row's Q-values; row's previous action becomes the choice (thread-safe per row).
  int choose(int row, double epsilon, Rng& rng);
  const float* q_values(int row) const { return q_.data() + static_cast<std::size_t>(row) * layout_.actions; }
  // Row's LSTM state, which the next forward() starts from.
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

// How an episode is acted and recorded.
struct ActOptions {
  double epsilon = 0;          // 0: greedy
  bool store_state = false;    // record the LSTM state before each step in the lived episode (R2D2)
  std::function<void()> after_step;  // called after every environment step (ε's per-step decay)
};

// One episode in each env (agent rows 0..n-1) from its current reset, stepped in lockstep: one
// batched forward pass per step, the per-env work (input, ε-greedy choice, env step, records) on
// worker threads from 16 envs up. Env i draws only from *rngs[i] (its random previous action,
// then its ε choices), so the result does not depend on the thread count. Fills lived[i] when
// `lived` is given.
std::vector<EpisodeOutcome> run_episodes(std::span<sim::Env* const> envs, Agent& agent, std::span<Rng* const> rngs,
                                         const TaskRules& rules, const ActOptions& options,
                                         std::vector<Episode>* lived = nullptr);

// The one-env case: an episode from env's current reset with agent row 0.
EpisodeOutcome run_episode(sim::Env& env, Agent& agent, Rng& rng, const TaskRules& rules, const ActOptions& options,
                           Episode* lived = nullptr);

}  // namespace hernav::rl
