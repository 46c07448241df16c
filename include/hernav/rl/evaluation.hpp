// Greedy evaluation under the thesis's protocol (a collision ends the episode as a failure) and
// its metrics: success, collision and time-out rates, success/failure ratio, steps of successful
// episodes, SPL (Anderson et al. 2018) and F1 (docs/agent.md defines it).
#pragma once
#include <optional>
#include <vector>

#include "hernav/rl/agent.hpp"
#include "hernav/sim/nav_grid.hpp"

namespace hernav::rl {

struct EvalMetrics {
  int episodes = 0;
  double success_rate = 0;
  double collision_rate = 0;
  double timeout_rate = 0;
  std::optional<double> success_failure_ratio;  // none when nothing failed
  double mean_steps_success = 0;                // NaN when nothing succeeded
  double median_steps_success = 0;
  double spl = 0;
  double f1 = 0;
  std::vector<int> action_counts;
};

// Metres of the shortest collision-free way from `start_cell` to any cell within the success
// distance of `goal` (breadth-first over the grid's moves; turns cost no distance).
double shortest_path_m(const sim::NavGrid& grid, int start_cell, const Eigen::Vector2d& goal, double success_distance);

EvalMetrics summarize(const std::vector<EpisodeOutcome>& outcomes, const std::vector<double>& shortest_m, int actions);

// `episodes` greedy episodes drawn from `seed` (the same set for every call), under the thesis's
// protocol whatever rules the env was made with.
// With parts > 1 only episodes k with k % parts == part are run (the others are drawn and
// skipped, so each keeps its start, goal and random streams): the MPI ranks' shares.
std::vector<EpisodeOutcome> evaluate_greedy(sim::Env& env, Agent& agent, int episodes, std::uint64_t seed,
                                            const TaskRules& rules, std::vector<double>* shortest_m = nullptr,
                                            int part = 0, int parts = 1);

// The metrics as one JSON object (the keys `hernav eval --json` prints).
std::string metrics_json(const EvalMetrics& m);

}  // namespace hernav::rl
