// The measures of a set of episodes: success, collision and time-out rates with their Wilson
// intervals, the success/failure ratio, steps of successful episodes, SPL (Anderson et al. 2018)
// twice: on the shortest path to within the success distance (what an oracle stop needs) and, as
// Habitat computes it, on the geodesic distance to the goal point (which an agent stopped at the
// radius can beat, so it reads higher); and F1 (docs/agent.md defines it).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "hernav/core/json_writer.hpp"
#include "hernav/core/statistics.hpp"
#include "hernav/task/episode.hpp"

namespace hernav::task {

struct EvalMetrics {
  int episodes = 0;
  double success_rate = 0;
  double collision_rate = 0;
  double timeout_rate = 0;
  Interval success_ci95, collision_ci95, timeout_ci95;  // Wilson intervals of the three rates
  std::optional<double> success_failure_ratio;  // none when nothing failed
  double mean_steps_success = 0;                // NaN when nothing succeeded
  double median_steps_success = 0;
  double spl = 0;             // on the shortest path to within the success distance (the oracle stop's)
  double spl_goal_point = 0;  // Habitat's: on the geodesic distance to the goal point itself
  double f1 = 0;
  std::vector<int> action_counts;
};

// How a scalar metric is named in JSON and where the experiment report puts it: its place (1, 2,
// ...) among the metrics results.json gives the mean and spread over seeds of, or 0 when it gives
// none.
struct EvalMetricInfo {
  const char* name;
  int summary_rank;
};

// Calls f(info, value) for every scalar metric, in the order metrics_json writes them (the action
// counts, a list, follow them); value is an int, a double or an optional<double>. The one list of
// the metrics: a new one needs a line here, and metrics_json and the report follow.
template <class F>
void for_each_metric(const EvalMetrics& m, F&& f) {
  f(EvalMetricInfo{"episodes", 0}, m.episodes);
  f(EvalMetricInfo{"success_rate", 1}, m.success_rate);
  f(EvalMetricInfo{"collision_rate", 2}, m.collision_rate);
  f(EvalMetricInfo{"timeout_rate", 3}, m.timeout_rate);
  f(EvalMetricInfo{"success_failure_ratio", 0}, m.success_failure_ratio);
  f(EvalMetricInfo{"mean_steps_success", 6}, m.mean_steps_success);
  f(EvalMetricInfo{"median_steps_success", 0}, m.median_steps_success);
  f(EvalMetricInfo{"spl", 4}, m.spl);
  f(EvalMetricInfo{"spl_goal_point", 0}, m.spl_goal_point);
  f(EvalMetricInfo{"f1", 5}, m.f1);
}

// Calls f(name, rate, interval) for each rate with a 95 % Wilson interval; metrics_json writes
// the interval as "<name>_ci95": [low, high].
template <class F>
void for_each_rate(const EvalMetrics& m, F&& f) {
  f("success_rate", m.success_rate, m.success_ci95);
  f("collision_rate", m.collision_rate, m.collision_ci95);
  f("timeout_rate", m.timeout_rate, m.timeout_ci95);
}

// The names of the metrics the experiment report summarises over seeds, by summary_rank.
std::vector<std::string> summarised_metrics();

// The record the thesis's rule (a collision fails the episode) would have left of an episode
// played with collisions not ending it: the same episode up to its first collision, when it ends
// as a collision. An agent that acts greedily acts the same until then, so one greedy run gives
// both rules' outcomes.
EpisodeRecord under_thesis_rule(const EpisodeRecord& played, double grid_size);

// The measures of `records`, whose actions come from a set of `actions`.
EvalMetrics summarize(const std::vector<EpisodeRecord>& records, int actions);

// The metrics as one JSON object (the keys `hernav eval --json` prints), and as a JsonObject
// that more members may follow.
std::string metrics_json(const EvalMetrics& m);
JsonObject metrics_object(const EvalMetrics& m);

}  // namespace hernav::task
