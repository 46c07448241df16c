#include "hernav/rl/agent.hpp"

#include <algorithm>

#include <omp.h>

#include "hernav/core/error.hpp"

namespace hernav::rl {

Agent::Agent(DrqnNetwork& network, const task::ObservationLayout& layout, const task::LatentTable& latents, int count)
    : network_(network),
      layout_(layout),
      latents_(latents),
      count_(count),
      hidden_(network.config().lstm_units) {
  x_.resize({1, count, layout.size()});
  x_.zero();
  h_.resize({count, hidden_});
  c_.resize({count, hidden_});
  h_.zero();
  c_.zero();
  q_.resize({1, count, layout.actions});
  q_.zero();
  blocked_.assign(static_cast<std::size_t>(count) * static_cast<std::size_t>(layout.actions), 0);
}

void Agent::begin_episode(int row) {
  std::fill_n(h_.data() + static_cast<std::size_t>(row) * hidden_, hidden_, 0.0f);
  std::fill_n(c_.data() + static_cast<std::size_t>(row) * hidden_, hidden_, 0.0f);
}

void Agent::observe(int row, const task::NavTask& task) {
  task.observe(layout_, latents_, x_.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(layout_.size()));
  if (!oracle_) return;
  const task::TaskState& s = task.state();
  const sim::NavGrid& grid = *task.sim().world(s.agent.scene).grid;
  for (int a = 0; a < layout_.actions; ++a)  // STOP (task.stop_action) never collides
    blocked_[static_cast<std::size_t>(row * layout_.actions + a)] =
        !task.rules().is_stop(a) && grid.apply(s.agent.pose, static_cast<sim::Action>(a)).collided;
}

void Agent::forward() {
  const nn::Tensor<float>& q = network_.forward(x_, &h_, &c_);
  std::copy_n(network_.lstm().final_h().data(), h_.size(), h_.data());
  std::copy_n(network_.lstm().final_c().data(), c_.size(), c_.data());
  std::copy_n(q.data(), q.size(), q_.data());
}

int Agent::choose(int row, double epsilon, Rng& rng) const {
  const float* q = q_values(row);
  if (oracle_) {  // the same rule over the open actions (turns never collide, so there is one)
    const char* blocked = blocked_.data() + static_cast<std::size_t>(row * layout_.actions);
    std::vector<int> open;
    for (int a = 0; a < layout_.actions; ++a)
      if (!blocked[a]) open.push_back(a);
    int action = open.front();
    for (const int a : open)
      if (q[a] > q[action]) action = a;
    if (epsilon > 0 && rng.chance(epsilon)) action = open[rng.below(open.size())];
    return action;
  }
  int action = static_cast<int>(std::max_element(q, q + layout_.actions) - q);
  if (epsilon > 0 && rng.chance(epsilon)) action = static_cast<int>(rng.below(static_cast<std::uint64_t>(layout_.actions)));
  return action;
}

namespace {

// f(0) .. f(count - 1), on `threads` worker threads when more than one (an OpenMP region costs
// more than one env's step when there is nothing to share).
template <class F>
void for_each_row(int count, int threads, const F& f) {
  if (threads > 1) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int i = 0; i < count; ++i) f(i);
  } else {
    for (int i = 0; i < count; ++i) f(i);
  }
}

// The lived episode's start, from the task's current reset.
void begin_lived(const task::NavTask& task, Episode& lived) {
  const task::TaskState& start = task.state();
  lived = Episode();
  lived.scene = start.agent.scene;
  lived.goal = start.goal.cast<float>();
  lived.first_previous_action = start.previous_action;
}

// One step's share of the lived episode: the state before it and the task's state after it.
void record_lived(const task::TaskState& before, const task::NavTask& task, int action, bool collided, Episode& lived) {
  EpisodeStep step;
  step.pose = before.agent.pose;
  step.next_pose = task.state().agent.pose;
  step.action = static_cast<std::uint8_t>(action);
  step.collided = collided;
  step.position = before.agent.position.cast<float>();
  step.next_position = task.state().agent.position.cast<float>();
  lived.steps.push_back(step);
}

}  // namespace

std::vector<task::EpisodeRecord> run_episodes(std::span<task::NavTask* const> tasks, Agent& agent,
                                              std::span<Rng* const> rngs, const ActOptions& options,
                                              std::vector<Episode>* lived) {
  const int count = static_cast<int>(tasks.size());
  if (count > agent.count() || rngs.size() != tasks.size())
    fail("run_episodes: ", count, " episodes need as many agent rows and random streams");
  const auto index = [](int i) { return static_cast<std::size_t>(i); };
  if (lived) lived->assign(static_cast<std::size_t>(count), Episode());
  std::vector<char> running(static_cast<std::size_t>(count), 1);
  for (int i = 0; i < count; ++i) {
    if (tasks[index(i)]->over()) fail("run_episodes: task ", i, " has no episode running; reset it first");
    agent.begin_episode(i);
    if (lived) begin_lived(*tasks[index(i)], (*lived)[index(i)]);
  }
  const bool store_state = lived && options.store_state;
  // With the pose cache a step's per-env work (input row, choice, grid step, records) is about
  // a microsecond, less than handing it to another thread costs; on a shared 2-core machine 4
  // threaded envs collected 5 episodes/s against 1,400 on one thread (experiments/parallel-training/). So the
  // worker threads take the per-env work only from kThreadedEnvs envs up.
  constexpr int kThreadedEnvs = 16;
  const int threads = count >= kThreadedEnvs ? std::max(1, std::min(count, omp_get_max_threads())) : 1;
  // Finished tasks keep their row (batch N throughout); its outputs are ignored. The state a
  // lived step records is the one its observation is fed into.
  const auto observe = [&](int i) {
    if (!running[index(i)]) return;
    if (store_state) {
      Episode& episode = (*lived)[index(i)];
      episode.h.insert(episode.h.end(), agent.h(i), agent.h(i) + agent.hidden());
      episode.c.insert(episode.c.end(), agent.c(i), agent.c(i) + agent.hidden());
    }
    agent.observe(i, *tasks[index(i)]);
  };
  const auto step = [&](int i) {
    if (!running[index(i)]) return;
    task::NavTask& t = *tasks[index(i)];
    const task::TaskState before = t.state();
    const int action = agent.choose(i, options.epsilon, *rngs[index(i)]);
    const task::TaskStep r = t.step(action);
    if (lived) record_lived(before, t, action, r.collided, (*lived)[index(i)]);
    if (r.over()) running[index(i)] = 0;
  };
  for (int left = count; left > 0;) {
    for_each_row(count, threads, observe);
    agent.forward();
    for_each_row(count, threads, step);
    if (options.after_step)
      for (int k = 0; k < left; ++k) options.after_step();  // every running env stepped once
    left = static_cast<int>(std::count(running.begin(), running.end(), 1));
  }
  std::vector<task::EpisodeRecord> records;
  records.reserve(static_cast<std::size_t>(count));
  for (task::NavTask* t : tasks) records.push_back(t->record());
  return records;
}

task::EpisodeRecord run_episode(task::NavTask& task, Agent& agent, Rng& rng, const ActOptions& options,
                                Episode* lived) {
  task::NavTask* const tasks[] = {&task};
  Rng* const rngs[] = {&rng};
  std::vector<Episode> one;
  std::vector<task::EpisodeRecord> out = run_episodes(tasks, agent, rngs, options, lived ? &one : nullptr);
  if (lived) *lived = std::move(one.front());
  return std::move(out.front());
}

}  // namespace hernav::rl
