#include "hernav/rl/rank_share.hpp"

#include <algorithm>
#include <cmath>

#include "hernav/core/mpi.hpp"

namespace hernav::rl {
namespace {

// What the training log, ε and the progress need of an episode, as doubles for one allgather.
constexpr std::size_t kEpisodeFields = 5;

}  // namespace

std::vector<task::EpisodeRecord> gather_episodes(const std::vector<task::EpisodeRecord>& mine) {
  if (!mpi::active()) return mine;
  std::vector<double> packed;
  for (const auto& o : mine)
    packed.insert(packed.end(), {double(o.steps), double(o.success), double(o.collision), double(o.timeout),
                                 o.episode_return});
  const std::vector<double> all = mpi::allgather(packed);
  std::vector<task::EpisodeRecord> out(all.size() / kEpisodeFields);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double* p = all.data() + i * kEpisodeFields;
    out[i].steps = static_cast<int>(p[0]);
    out[i].success = p[1] != 0;
    out[i].collision = p[2] != 0;
    out[i].timeout = p[3] != 0;
    out[i].episode_return = p[4];
  }
  return out;
}

task::EvalMetrics evaluate_split(task::NavTask& task, Agent& actor, int episodes, std::uint64_t seed,
                                 task::GoalSet goals) {
  const int actions = task.action_count();
  const auto mine = evaluate_greedy(task, actor, episodes, seed, goals, mpi::rank(), mpi::size());
  if (!mpi::active()) return task::summarize(mine, actions);
  // Per episode: its index, success, collision, time-out, steps, metres, shortest and geodesic
  // metres and the count of each action (the metrics count actions; their order is not needed).
  const std::size_t fields = 8 + static_cast<std::size_t>(actions);
  std::vector<double> packed;
  for (std::size_t j = 0; j < mine.size(); ++j) {
    const auto& o = mine[j];
    packed.insert(packed.end(), {double(mpi::rank() + static_cast<int>(j) * mpi::size()), double(o.success),
                                 double(o.collision), double(o.timeout), double(o.steps), o.path_m,
                                 o.episode.shortest_path_m, o.episode.geodesic_m});
    for (int a = 0; a < actions; ++a) packed.push_back(double(std::count(o.actions.begin(), o.actions.end(), a)));
  }
  const std::vector<double> all = mpi::allgather(packed);
  std::vector<task::EpisodeRecord> outcomes(static_cast<std::size_t>(episodes));
  for (std::size_t i = 0; i + fields <= all.size(); i += fields) {
    const double* p = all.data() + i;
    const auto k = static_cast<std::size_t>(p[0]);
    task::EpisodeRecord& o = outcomes.at(k);
    o.success = p[1] != 0;
    o.collision = p[2] != 0;
    o.timeout = p[3] != 0;
    o.steps = static_cast<int>(p[4]);
    o.path_m = p[5];
    o.episode.shortest_path_m = p[6];
    o.episode.geodesic_m = p[7];
    for (int a = 0; a < actions; ++a) o.actions.insert(o.actions.end(), static_cast<std::size_t>(p[8 + a]), a);
  }
  return task::summarize(outcomes, actions);
}

}  // namespace hernav::rl
