#include "hernav/rl/her.hpp"

#include "hernav/core/error.hpp"

namespace hernav::rl {

namespace {

// One draw of a strategy: the position reached by the chosen step's action, its achieved goal.
Eigen::Vector2f draw_goal(HerStrategy strategy, const Episode& episode, int start, Rng& rng) {
  const int n = episode.length();
  int step = n - 1;
  switch (strategy) {
    case HerStrategy::final: step = n - 1; break;
    case HerStrategy::thesis:
    case HerStrategy::episode: step = static_cast<int>(rng.below(static_cast<std::uint64_t>(n))); break;
    case HerStrategy::future: step = start + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - start))); break;
  }
  return episode.steps[static_cast<std::size_t>(step)].next_position;
}

}  // namespace

std::optional<Eigen::Vector2f> relabelled_goal(HerStrategy strategy, const Episode& episode, int start, Rng& rng,
                                               const GoalAllowed& allowed) {
  // `final` has one candidate: more draws would give it again.
  const int tries = !allowed ? 1 : strategy == HerStrategy::final ? 1 : kRelabelTries;
  for (int t = 0; t < tries; ++t) {
    const Eigen::Vector2f goal = draw_goal(strategy, episode, start, rng);
    if (!allowed || allowed(episode.scene, goal)) return goal;
  }
  return std::nullopt;
}

std::vector<Episode> thesis_copies(const Episode& episode, int k, const task::TaskRules& rules, Rng& rng,
                                   const GoalAllowed& allowed) {
  std::vector<Episode> copies;
  if (episode.length() == 0) return copies;
  for (int c = 0; c < k; ++c) {
    Episode copy;
    copy.scene = episode.scene;
    copy.first_previous_action = episode.first_previous_action;
    copy.relabelled = true;
    const auto goal = relabelled_goal(HerStrategy::episode, episode, 0, rng, allowed);
    if (!goal) continue;
    copy.goal = *goal;
    const std::size_t hidden = episode.h.empty() ? 0 : episode.h.size() / episode.steps.size();
    for (const auto& step : episode.steps) {
      const std::size_t t = copy.steps.size();
      copy.steps.push_back(step);
      if (hidden) {  // the lived LSTM state travels with the copy
        copy.h.insert(copy.h.end(), episode.h.begin() + static_cast<std::ptrdiff_t>(t * hidden),
                      episode.h.begin() + static_cast<std::ptrdiff_t>((t + 1) * hidden));
        copy.c.insert(copy.c.end(), episode.c.begin() + static_cast<std::ptrdiff_t>(t * hidden),
                      episode.c.begin() + static_cast<std::ptrdiff_t>((t + 1) * hidden));
      }
      if (rules.terminal(rules.reached(episode.scene, step.next_position, copy.goal), false, rules.is_stop(step.action)))
        break;
    }
    copies.push_back(std::move(copy));
  }
  return copies;
}

}  // namespace hernav::rl
