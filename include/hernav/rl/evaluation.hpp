// Greedy evaluation under the thesis's protocol (a collision ends the episode as a failure); its
// measures are the task's (task/measures.hpp).
#pragma once
#include <cstdint>
#include <vector>

#include "hernav/rl/agent.hpp"
#include "hernav/task/measures.hpp"
#include "hernav/task/nav_task.hpp"

namespace hernav::rl {

// The task config of greedy evaluation: the thesis's protocol (a collision ends the episode as a
// failure), whatever the training rule; and the one that lets an episode go on after a collision,
// which evaluate_episodes plays.
task::TaskConfig evaluation_rules(const task::TaskConfig& config);
task::TaskConfig collisions_not_fatal(const task::TaskConfig& config);

// `episodes` greedy episodes drawn from `seed` (the same set for every call), under the thesis's
// protocol: `task` must end its episodes at a collision (evaluation_rules).
// Episode k draws its start, goal and random previous action from a stream of its own
// (Rng::stream_seed(seed, k)). With parts > 1 only episodes k with k % parts == part are run:
// the MPI ranks' shares, each episode the same as in an unsplit evaluation.
// Goals come from `goals` (task.goal_split): training, held-out validation or any goals.
std::vector<task::EpisodeRecord> evaluate_greedy(task::NavTask& task, Agent& agent, int episodes, std::uint64_t seed,
                                                 task::GoalSet goals, int part = 0, int parts = 1);

// The episodes evaluate_greedy(task, agent, episodes, seed, goals) plays, as data.
std::vector<task::EpisodeSpec> draw_evaluation_episodes(const task::NavTask& task, int episodes, std::uint64_t seed,
                                                        task::GoalSet goals);

// Each episode's outcome under both collision rules: `collisions_not_fatal` as played (a blocked
// move fails and the episode goes on: the literature's rule), `thesis` the same episode cut at its
// first collision (task::under_thesis_rule), which is what evaluate_greedy records.
struct GreedyOutcomes {
  std::vector<task::EpisodeRecord> thesis, collisions_not_fatal;
};

// Greedy episodes of `episodes`, played once with collisions not ending them: `task` must be
// such a task (an Error otherwise).
GreedyOutcomes evaluate_episodes(task::NavTask& task, Agent& agent, const std::vector<task::EpisodeSpec>& episodes);

}  // namespace hernav::rl
