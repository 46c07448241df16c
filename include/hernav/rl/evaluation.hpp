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
// failure), whatever the training rule.
task::TaskConfig evaluation_rules(const task::TaskConfig& config);

// `episodes` greedy episodes drawn from `seed` (the same set for every call), under the thesis's
// protocol: `task` must end its episodes at a collision (evaluation_rules).
// Episode k draws its start, goal and random previous action from a stream of its own
// (Rng::stream_seed(seed, k)). With parts > 1 only episodes k with k % parts == part are run:
// the MPI ranks' shares, each episode the same as in an unsplit evaluation.
// Goals come from `goals` (task.goal_split): training, held-out validation or any goals.
std::vector<task::EpisodeRecord> evaluate_greedy(task::NavTask& task, Agent& agent, int episodes, std::uint64_t seed,
                                                 task::GoalSet goals, int part = 0, int parts = 1);

}  // namespace hernav::rl
