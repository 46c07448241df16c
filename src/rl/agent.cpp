#include "hernav/rl/agent.hpp"

#include <algorithm>

namespace hernav::rl {

Agent::Agent(DrqnNetwork& network, const ObservationLayout& layout, const LatentTable& latents)
    : network_(network), layout_(layout), latents_(latents) {
  const int hidden = network.config().lstm_units;
  x_.resize({1, 1, layout.size()});
  h_.resize({1, hidden});
  c_.resize({1, hidden});
  begin_episode(0);
}

void Agent::begin_episode(int previous_action) {
  h_.zero();
  c_.zero();
  previous_action_ = previous_action;
}

int Agent::act(const sim::Observation& o, double epsilon, Rng& rng) {
  write_observation(layout_, latents_.code(o.scene, o.pose), o.position.cast<float>(), o.goal.cast<float>(),
                    previous_action_, x_.data());
  const nn::Tensor<float>& q = network_.forward(x_, &h_, &c_);
  std::copy_n(network_.lstm().final_h().data(), h_.size(), h_.data());
  std::copy_n(network_.lstm().final_c().data(), c_.size(), c_.data());
  q_.assign(q.data(), q.data() + layout_.actions);
  int action = static_cast<int>(std::max_element(q_.begin(), q_.end()) - q_.begin());
  if (epsilon > 0 && rng.chance(epsilon)) action = static_cast<int>(rng.below(static_cast<std::uint64_t>(layout_.actions)));
  previous_action_ = action;
  return action;
}

EpisodeOutcome run_episode(sim::Env& env, Agent& agent, double epsilon, Rng& rng, const TaskRules& rules,
                           Episode* lived, const std::function<void()>& after_step, bool store_state) {
  const sim::Observation start = env.observation();
  EpisodeOutcome out;
  out.scene = start.scene;
  out.start_pose = start.pose;
  out.goal_cell = start.goal_cell;
  out.poses.push_back(start.pose);
  const int first_previous = static_cast<int>(rng.below(static_cast<std::uint64_t>(env.action_count())));
  agent.begin_episode(first_previous);
  if (lived) {
    *lived = Episode();
    lived->scene = start.scene;
    lived->goal = start.goal.cast<float>();
    lived->first_previous_action = first_previous;
  }
  const double grid = env.world(start.scene).grid->grid_size();
  for (;;) {
    const sim::Observation o = env.observation();
    if (lived && store_state) {
      lived->h.insert(lived->h.end(), agent.h().data(), agent.h().data() + agent.h().size());
      lived->c.insert(lived->c.end(), agent.c().data(), agent.c().data() + agent.c().size());
    }
    const int action = agent.act(o, epsilon, rng);
    const sim::StepResult r = env.step(static_cast<sim::Action>(action));
    out.actions.push_back(action);
    out.poses.push_back(r.observation.pose);
    out.episode_return += reward(rules.reward, r.previous_distance, r.observation.distance, r.collided, rules.success_distance);
    if (r.observation.cell != o.cell) out.path_m += grid;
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
    if (after_step) after_step();
    if (r.over()) {
      out.success = r.reached;
      out.timeout = r.timed_out;
      out.steps = r.steps;
      return out;
    }
  }
}

}  // namespace hernav::rl
