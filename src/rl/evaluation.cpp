#include "hernav/rl/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

#include "hernav/core/error.hpp"
#include "hernav/core/json_writer.hpp"

namespace hernav::rl {

double shortest_path_m(const sim::NavGrid& grid, int start_cell, const Eigen::Vector2d& goal, double success_distance) {
  std::vector<int> distance(static_cast<std::size_t>(grid.cell_count()), -1);
  std::deque<int> queue{start_cell};
  distance[static_cast<std::size_t>(start_cell)] = 0;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    if (within((grid.position(c) - goal).norm(), success_distance))
      return distance[static_cast<std::size_t>(c)] * grid.grid_size();
    for (int d = 0; d < sim::kHeadings; ++d) {
      const int n = grid.neighbour(c, d);
      if (n >= 0 && distance[static_cast<std::size_t>(n)] < 0) {
        distance[static_cast<std::size_t>(n)] = distance[static_cast<std::size_t>(c)] + 1;
        queue.push_back(n);
      }
    }
  }
  return NAN;  // unreachable goals are not drawn by the env
}

EvalMetrics summarize(const std::vector<EpisodeOutcome>& outcomes, const std::vector<double>& shortest_m, int actions) {
  EvalMetrics m;
  m.episodes = static_cast<int>(outcomes.size());
  m.action_counts.assign(static_cast<std::size_t>(actions), 0);
  if (outcomes.empty()) return m;
  int successes = 0, collisions = 0, timeouts = 0;
  std::vector<int> steps;
  double spl = 0;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto& o = outcomes[i];
    for (const int a : o.actions) ++m.action_counts[static_cast<std::size_t>(a)];
    if (o.success) {
      ++successes;
      steps.push_back(o.steps);
      const double l = i < shortest_m.size() ? shortest_m[i] : NAN;
      if (std::isfinite(l)) spl += l <= 0 ? 1.0 : l / std::max(l, o.path_m);
    } else if (o.collision) {
      ++collisions;
    } else if (o.timeout) {
      ++timeouts;
    }
  }
  const double n = double(outcomes.size());
  m.success_rate = successes / n;
  m.collision_rate = collisions / n;
  m.timeout_rate = timeouts / n;
  m.success_ci95 = wilson_interval(successes, n);
  m.collision_ci95 = wilson_interval(collisions, n);
  m.timeout_ci95 = wilson_interval(timeouts, n);
  const int failures = static_cast<int>(outcomes.size()) - successes;
  if (failures > 0) m.success_failure_ratio = double(successes) / failures;
  std::sort(steps.begin(), steps.end());
  m.mean_steps_success = steps.empty() ? NAN : std::accumulate(steps.begin(), steps.end(), 0.0) / double(steps.size());
  m.median_steps_success = steps.empty() ? NAN
                                         : (steps.size() % 2 ? steps[steps.size() / 2]
                                                             : 0.5 * (steps[steps.size() / 2 - 1] + steps[steps.size() / 2]));
  m.spl = spl / n;
  // F1 of "reaching the goal": precision = successes / (successes + collisions), recall = success rate.
  const double precision = successes + collisions > 0 ? double(successes) / (successes + collisions) : 0.0;
  const double recall = m.success_rate;
  m.f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
  return m;
}

std::vector<EpisodeOutcome> evaluate_greedy(sim::Env& env, Agent& agent, int episodes, std::uint64_t seed,
                                            const TaskRules& rules, sim::GoalSet goals,
                                            std::vector<double>* shortest_m, int part, int parts) {
  if (!env.config().collision_ends_episode) fail("evaluate: the env must end episodes at a collision (thesis protocol)");
  if (parts < 1 || part < 0 || part >= parts) fail("evaluate: part ", part, " of ", parts);
  std::vector<EpisodeOutcome> outcomes;
  for (int k = part; k < episodes; k += parts) {
    // Episode k's start, goal and random previous action come from its own stream.
    Rng rng(Rng::stream_seed(seed, static_cast<std::uint64_t>(k)));
    const sim::Observation o = env.reset(rng, goals);
    if (shortest_m)
      shortest_m->push_back(shortest_path_m(*env.world(o.scene).grid, o.cell, o.goal, env.config().success_distance));
    outcomes.push_back(run_episode(env, agent, rng, rules, ActOptions{}));
  }
  return outcomes;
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

}  // namespace hernav::rl
