#include "hernav/rl/evaluation.hpp"

#include "hernav/core/error.hpp"

namespace hernav::rl {

task::TaskConfig evaluation_rules(const task::TaskConfig& config) {
  task::TaskConfig rules = config;
  rules.collision_ends_episode = true;
  return rules;
}

task::TaskConfig collisions_not_fatal(const task::TaskConfig& config) {
  task::TaskConfig rules = config;
  rules.collision_ends_episode = false;
  return rules;
}

std::vector<task::EpisodeSpec> draw_evaluation_episodes(const task::NavTask& task, int episodes, std::uint64_t seed,
                                                        task::GoalSet goals) {
  std::vector<task::EpisodeSpec> out;
  for (int k = 0; k < episodes; ++k) {
    // As NavTask::reset draws them from episode k's stream in evaluate_greedy.
    Rng rng(Rng::stream_seed(seed, static_cast<std::uint64_t>(k)));
    task::EpisodeSpec e = task.draw(rng, goals);
    e.previous_action = static_cast<int>(rng.below(static_cast<std::uint64_t>(task.action_count())));
    out.push_back(e);
  }
  return out;
}

GreedyOutcomes evaluate_episodes(task::NavTask& task, Agent& agent, const std::vector<task::EpisodeSpec>& episodes) {
  if (task.config().collision_ends_episode)
    fail("evaluate: the task must let episodes go on after a collision (collisions_not_fatal)");
  GreedyOutcomes out;
  Rng unused(1);  // a greedy agent draws nothing
  for (const task::EpisodeSpec& e : episodes) {
    task.begin(e);
    out.collisions_not_fatal.push_back(run_episode(task, agent, unused, ActOptions{}));
    out.thesis.push_back(task::under_thesis_rule(out.collisions_not_fatal.back(),
                                                 task.sim().world(e.scene).grid->grid_size()));
  }
  return out;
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
