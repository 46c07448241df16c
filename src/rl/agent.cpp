#include "hernav/rl/agent.hpp"

#include <algorithm>

#include <omp.h>

#include "hernav/core/error.hpp"

namespace hernav::rl {

Agent::Agent(DrqnNetwork& network, const ObservationLayout& layout, const LatentTable& latents, int count)
    : network_(network),
      layout_(layout),
      latents_(latents),
      count_(count),
      hidden_(network.config().lstm_units),
      previous_action_(static_cast<std::size_t>(count), 0) {
  x_.resize({1, count, layout.size()});
  x_.zero();
  h_.resize({count, hidden_});
  c_.resize({count, hidden_});
  h_.zero();
  c_.zero();
  q_.resize({1, count, layout.actions});
  q_.zero();
}

void Agent::begin_episode(int row, int previous_action) {
  std::fill_n(h_.data() + static_cast<std::size_t>(row) * hidden_, hidden_, 0.0f);
  std::fill_n(c_.data() + static_cast<std::size_t>(row) * hidden_, hidden_, 0.0f);
  previous_action_[static_cast<std::size_t>(row)] = previous_action;
}

void Agent::observe(int row, const sim::Observation& o) {
  write_observation(layout_, latents_.code(o.scene, o.pose), o.position.cast<float>(), o.goal.cast<float>(),
                    previous_action_[static_cast<std::size_t>(row)],
                    x_.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(layout_.size()));
}

void Agent::forward() {
  const nn::Tensor<float>& q = network_.forward(x_, &h_, &c_);
  std::copy_n(network_.lstm().final_h().data(), h_.size(), h_.data());
  std::copy_n(network_.lstm().final_c().data(), c_.size(), c_.data());
  std::copy_n(q.data(), q.size(), q_.data());
}

int Agent::choose(int row, double epsilon, Rng& rng) {
  const float* q = q_values(row);
  int action = static_cast<int>(std::max_element(q, q + layout_.actions) - q);
  if (epsilon > 0 && rng.chance(epsilon)) action = static_cast<int>(rng.below(static_cast<std::uint64_t>(layout_.actions)));
  previous_action_[static_cast<std::size_t>(row)] = action;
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

// The outcome's and the lived episode's start, from the env's current reset.
void begin_records(const sim::Env& env, int first_previous, EpisodeOutcome& out, Episode* lived) {
  const sim::Observation& start = env.observation();
  out.scene = start.scene;
  out.start_pose = start.pose;
  out.goal_cell = start.goal_cell;
  out.poses.push_back(start.pose);
  if (lived) {
    *lived = Episode();
    lived->scene = start.scene;
    lived->goal = start.goal.cast<float>();
    lived->first_previous_action = first_previous;
  }
}

// One step's share of the outcome and the lived episode; ends the outcome when the step did.
void record_step(const sim::Env& env, const TaskRules& rules, const sim::Observation& o, int action,
                 const sim::StepResult& r, EpisodeOutcome& out, Episode* lived) {
  out.actions.push_back(action);
  out.poses.push_back(r.observation.pose);
  out.episode_return += reward(rules.reward, r.previous_distance, r.observation.distance, r.collided, rules.success_distance);
  if (r.observation.cell != o.cell) out.path_m += env.world(o.scene).grid->grid_size();
  out.collision = out.collision || r.collided;
  if (lived) {
    EpisodeStep step;
    step.pose = o.pose;
    step.next_pose = r.observation.pose;
    step.action = static_cast<std::uint8_t>(action);
    step.collided = r.collided;
    step.position = o.position.cast<float>();
    step.next_position = r.observation.position.cast<float>();
    lived->steps.push_back(step);
  }
  if (r.over()) {
    out.success = r.reached;
    out.timeout = r.timed_out;
    out.steps = r.steps;
  }
}

}  // namespace

std::vector<EpisodeOutcome> run_episodes(std::span<sim::Env* const> envs, Agent& agent, std::span<Rng* const> rngs,
                                         const TaskRules& rules, const ActOptions& options, std::vector<Episode>* lived) {
  const int count = static_cast<int>(envs.size());
  if (count > agent.count() || rngs.size() != envs.size())
    fail("run_episodes: ", count, " episodes need as many agent rows and random streams");
  std::vector<EpisodeOutcome> out(static_cast<std::size_t>(count));
  if (lived) lived->assign(static_cast<std::size_t>(count), Episode());
  std::vector<char> running(static_cast<std::size_t>(count), 1);
  const auto index = [](int i) { return static_cast<std::size_t>(i); };
  for (int i = 0; i < count; ++i) {
    const int first_previous = static_cast<int>(rngs[index(i)]->below(static_cast<std::uint64_t>(envs[index(i)]->action_count())));
    agent.begin_episode(i, first_previous);
    begin_records(*envs[index(i)], first_previous, out[index(i)], lived ? &(*lived)[index(i)] : nullptr);
  }
  const bool store_state = lived && options.store_state;
  // With the pose cache a step's per-env work (input row, choice, grid step, records) is about
  // a microsecond, less than handing it to another thread costs; on a shared 2-core machine 4
  // threaded envs collected 5 episodes/s against 1,400 on one thread (docs/scaling.md). So the
  // worker threads take the per-env work only from kThreadedEnvs envs up.
  constexpr int kThreadedEnvs = 16;
  const int threads = count >= kThreadedEnvs ? std::max(1, std::min(count, omp_get_max_threads())) : 1;
  // Finished envs keep their row (batch N throughout); its outputs are ignored. The state a
  // lived step records is the one its observation is fed into.
  const auto observe = [&](int i) {
    if (!running[index(i)]) return;
    if (store_state) {
      Episode& episode = (*lived)[index(i)];
      episode.h.insert(episode.h.end(), agent.h(i), agent.h(i) + agent.hidden());
      episode.c.insert(episode.c.end(), agent.c(i), agent.c(i) + agent.hidden());
    }
    agent.observe(i, envs[index(i)]->observation());
  };
  const auto step = [&](int i) {
    if (!running[index(i)]) return;
    sim::Env& env = *envs[index(i)];
    const sim::Observation o = env.observation();
    const int action = agent.choose(i, options.epsilon, *rngs[index(i)]);
    const sim::StepResult r = env.step(static_cast<sim::Action>(action));
    record_step(env, rules, o, action, r, out[index(i)], lived ? &(*lived)[index(i)] : nullptr);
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
  return out;
}

EpisodeOutcome run_episode(sim::Env& env, Agent& agent, Rng& rng, const TaskRules& rules, const ActOptions& options,
                           Episode* lived) {
  sim::Env* const envs[] = {&env};
  Rng* const rngs[] = {&rng};
  std::vector<Episode> one;
  std::vector<EpisodeOutcome> out = run_episodes(envs, agent, rngs, rules, options, lived ? &one : nullptr);
  if (lived) *lived = std::move(one.front());
  return std::move(out.front());
}

}  // namespace hernav::rl
