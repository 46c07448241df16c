#include "hernav/rl/her.hpp"

#include "hernav/core/error.hpp"
#include "hernav/rl/reward.hpp"

namespace hernav::rl {

Eigen::Vector2f relabelled_goal(HerStrategy strategy, const Episode& episode, int start, Rng& rng) {
  const int n = episode.length();
  int step = n - 1;
  switch (strategy) {
    case HerStrategy::final: step = n - 1; break;
    case HerStrategy::thesis:
    case HerStrategy::episode: step = static_cast<int>(rng.below(static_cast<std::uint64_t>(n))); break;
    case HerStrategy::future: step = start + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - start))); break;
  }
  // The position reached by that step's action: the achieved goal of step `step`.
  return episode.steps[static_cast<std::size_t>(step)].next_position;
}

std::vector<Episode> thesis_copies(const Episode& episode, int k, double success_distance, Rng& rng) {
  std::vector<Episode> copies;
  if (episode.length() == 0) return copies;
  for (int c = 0; c < k; ++c) {
    Episode copy;
    copy.scene = episode.scene;
    copy.first_previous_action = episode.first_previous_action;
    copy.relabelled = true;
    copy.goal = relabelled_goal(HerStrategy::episode, episode, 0, rng);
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
      if (within((step.next_position - copy.goal).norm(), success_distance)) break;
    }
    copies.push_back(std::move(copy));
  }
  return copies;
}

}  // namespace hernav::rl
