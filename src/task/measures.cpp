#include "hernav/task/measures.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "hernav/sim/nav_grid.hpp"

namespace hernav::task {

EpisodeRecord under_thesis_rule(const EpisodeRecord& played, double grid_size) {
  if (played.first_collision_step <= 0) return played;
  EpisodeRecord cut = played;
  const auto steps = static_cast<std::size_t>(played.first_collision_step);
  cut.actions.resize(steps);
  cut.poses.resize(steps + 1);
  cut.success = false;
  cut.timeout = false;
  cut.stopped_away = false;
  cut.collision = true;
  cut.steps = played.first_collision_step;
  cut.path_m = 0;
  for (std::size_t t = 1; t < cut.poses.size(); ++t)
    if (sim::NavGrid::pose_cell(cut.poses[t]) != sim::NavGrid::pose_cell(cut.poses[t - 1])) cut.path_m += grid_size;
  cut.episode_return = NAN;  // the rewards of a cut episode are not kept
  return cut;
}

EvalMetrics summarize(const std::vector<EpisodeRecord>& records, int actions) {
  EvalMetrics m;
  m.episodes = static_cast<int>(records.size());
  m.action_counts.assign(static_cast<std::size_t>(actions), 0);
  if (records.empty()) return m;
  int successes = 0, collisions = 0, timeouts = 0;
  std::vector<int> steps;
  double spl = 0, spl_goal_point = 0;
  for (const auto& o : records) {
    for (const int a : o.actions) ++m.action_counts[static_cast<std::size_t>(a)];
    if (o.success) {
      ++successes;
      steps.push_back(o.steps);
      const double l = o.episode.shortest_path_m;
      if (std::isfinite(l)) spl += l <= 0 ? 1.0 : l / std::max(l, o.path_m);
      const double g = o.episode.geodesic_m;
      if (std::isfinite(g)) spl_goal_point += g <= 0 ? 1.0 : g / std::max(g, o.path_m);
    } else if (o.collision) {
      ++collisions;
    } else if (o.timeout) {
      ++timeouts;
    }
  }
  const double n = double(records.size());
  m.success_rate = successes / n;
  m.collision_rate = collisions / n;
  m.timeout_rate = timeouts / n;
  m.success_ci95 = wilson_interval(successes, n);
  m.collision_ci95 = wilson_interval(collisions, n);
  m.timeout_ci95 = wilson_interval(timeouts, n);
  const int failures = static_cast<int>(records.size()) - successes;
  if (failures > 0) m.success_failure_ratio = double(successes) / failures;
  std::sort(steps.begin(), steps.end());
  m.mean_steps_success = steps.empty() ? NAN : std::accumulate(steps.begin(), steps.end(), 0.0) / double(steps.size());
  m.median_steps_success = steps.empty() ? NAN
                                         : (steps.size() % 2 ? steps[steps.size() / 2]
                                                             : 0.5 * (steps[steps.size() / 2 - 1] + steps[steps.size() / 2]));
  m.spl = spl / n;
  m.spl_goal_point = spl_goal_point / n;
  // F1 of "reaching the goal": precision = successes / (successes + collisions), recall = success rate.
  const double precision = successes + collisions > 0 ? double(successes) / (successes + collisions) : 0.0;
  const double recall = m.success_rate;
  m.f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
  return m;
}

std::vector<std::string> summarised_metrics() {
  std::vector<std::pair<int, std::string>> ranked;
  for_each_metric(EvalMetrics{}, [&](const EvalMetricInfo& info, const auto&) {
    if (info.summary_rank > 0) ranked.emplace_back(info.summary_rank, info.name);
  });
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> names;
  for (auto& [rank, name] : ranked) names.push_back(std::move(name));
  return names;
}

std::string metrics_json(const EvalMetrics& m) { return metrics_object(m).str(); }

JsonObject metrics_object(const EvalMetrics& m) {
  JsonObject json;
  for_each_metric(m, [&](const EvalMetricInfo& info, const auto& value) { json.add(info.name, value); });
  for_each_rate(m, [&](const char* name, double, const Interval& ci) {
    json.add(std::string(name) + "_ci95", std::vector<double>{ci.low, ci.high});
  });
  json.add("action_counts", m.action_counts);
  return json;
}

}  // namespace hernav::task
