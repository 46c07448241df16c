// The acting side of the DRQN: one LSTM state per environment (a row) carried through its
// episode, one forward pass of the online network per step for all rows together, and an
// ε-greedy choice per row. One environment is the count-1 case. The episodes are task::NavTask's.
#pragma once
#include <functional>
#include <span>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/rl/drqn_network.hpp"
#include "hernav/rl/episode.hpp"
#include "hernav/task/nav_task.hpp"

namespace hernav::rl {

class Agent {
 public:
  Agent(DrqnNetwork& network, const task::ObservationLayout& layout, const task::LatentTable& latents, int count = 1);

  int count() const { return count_; }
  // Zeroes row's LSTM state.
  void begin_episode(int row);
  // Writes row's input from the task's episode; rows are independent, so worker threads may fill
  // different rows at once.
  void observe(int row, const task::NavTask& task);
  // Q-values of every row from its input and state; the state moves on (always, so it follows
  // the episode whatever is chosen).
  void forward();
  // ε-greedy over row's Q-values (thread-safe per row); with the oracle, over the actions that
  // would not collide from the pose observe() last saw.
  int choose(int row, double epsilon, Rng& rng) const;
  // rl.oracle: mask the moves that would collide (a reference for perfect obstacle perception).
  void set_oracle(bool on) { oracle_ = on; }
  const float* q_values(int row) const { return q_.data() + static_cast<std::size_t>(row) * layout_.actions; }
  // Row's LSTM state, which the next forward() starts from.
  const float* h(int row) const { return h_.data() + static_cast<std::size_t>(row) * hidden_; }
  const float* c(int row) const { return c_.data() + static_cast<std::size_t>(row) * hidden_; }
  int hidden() const { return hidden_; }

 private:
  DrqnNetwork& network_;
  task::ObservationLayout layout_;
  const task::LatentTable& latents_;
  int count_, hidden_;
  nn::Tensor<float> x_, h_, c_, q_;
  bool oracle_ = false;
  std::vector<char> blocked_;  // per row and action, from the last observe() (the oracle's)
};

// How an episode is acted and recorded.
struct ActOptions {
  double epsilon = 0;          // 0: greedy
  bool store_state = false;    // record the LSTM state before each step in the lived episode (R2D2)
  std::function<void()> after_step;  // called after every environment step (ε's per-step decay)
};

// One episode in each task (agent rows 0..n-1) from its current reset, stepped in lockstep: one
// batched forward pass per step, the per-task work (input, ε-greedy choice, step, records) on
// worker threads from 16 tasks up. Task i's ε choices draw only from *rngs[i], so the result does
// not depend on the thread count. Returns each task's record; fills lived[i] when `lived` is given.
std::vector<task::EpisodeRecord> run_episodes(std::span<task::NavTask* const> tasks, Agent& agent,
                                              std::span<Rng* const> rngs, const ActOptions& options,
                                              std::vector<Episode>* lived = nullptr);

// The one-task case: an episode from the task's current reset with agent row 0.
task::EpisodeRecord run_episode(task::NavTask& task, Agent& agent, Rng& rng, const ActOptions& options,
                                Episode* lived = nullptr);

}  // namespace hernav::rl
