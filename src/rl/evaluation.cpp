#include "hernav/rl/evaluation.hpp"

#include "hernav/core/error.hpp"

namespace hernav::rl {

task::TaskConfig evaluation_rules(const task::TaskConfig& config) {
  task::TaskConfig rules = config;
  rules.collision_ends_episode = true;
  return rules;
}

std::vector<task::EpisodeRecord> evaluate_greedy(task::NavTask& task, Agent& agent, int episodes, std::uint64_t seed,
                                                 task::GoalSet goals, int part, int parts) {
  if (!task.config().collision_ends_episode)
    fail("evaluate: the task must end episodes at a collision (thesis protocol)");
  if (parts < 1 || part < 0 || part >= parts) fail("evaluate: part ", part, " of ", parts);
  std::vector<task::EpisodeRecord> records;
  for (int k = part; k < episodes; k += parts) {
    // Episode k's start, goal and random previous action come from its own stream.
    Rng rng(Rng::stream_seed(seed, static_cast<std::uint64_t>(k)));
    task.reset(rng, goals);
    records.push_back(run_episode(task, agent, rng, ActOptions{}));
  }
  return records;
}

}  // namespace hernav::rl
