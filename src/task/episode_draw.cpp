#include "hernav/task/episode_draw.hpp"

#include <algorithm>

#include "hernav/core/error.hpp"
#include "hernav/core/rng.hpp"

namespace hernav::task {

int distance_bin(const std::vector<double>& edges, double geodesic_m) {
  int bin = -1;
  for (std::size_t k = 0; k < edges.size(); ++k)
    if (geodesic_m >= edges[k]) bin = static_cast<int>(k);
  return bin;
}

namespace {

// One random start pose, goal and previous action of room `scene` whose goal is at least the
// first edge away, in `bin` (any bin when bin < 0); false after `attempts` tries.
bool try_draw(const NavTask& task, int scene, const EpisodeDrawConfig& config, int bin, Rng& rng, int attempts,
              EpisodeSpec& out) {
  const sim::NavGrid& grid = *task.sim().world(scene).grid;
  const std::vector<int>& goals = task.goal_cells(scene).of(config.goals);
  if (goals.empty()) return false;
  for (int a = 0; a < attempts; ++a) {
    const int start = static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.cell_count())));
    const int goal = goals[rng.below(goals.size())];
    const int heading = static_cast<int>(rng.below(sim::kHeadings));
    const int previous = static_cast<int>(rng.below(static_cast<std::uint64_t>(task.action_count())));
    EpisodeSpec e = task.episode(scene, sim::NavGrid::pose_index(start, heading), goal, previous);
    const int b = distance_bin(config.bin_edges_m, e.geodesic_m);
    if (b < 0 || (bin >= 0 && b != bin) || task.rules().reached(e.euclidean_m)) continue;
    out = e;
    return true;
  }
  return false;
}

}  // namespace

std::vector<EpisodeSpec> draw_episode_set(const NavTask& task, const EpisodeDrawConfig& config) {
  const auto& edges = config.bin_edges_m;
  if (edges.empty() || !(edges.front() > 0) || !std::is_sorted(edges.begin(), edges.end()) ||
      std::adjacent_find(edges.begin(), edges.end()) != edges.end())
    fail("episodes: the distance bins' edges must be positive and increasing");
  if (config.per_room < 1) fail("episodes: per_room is ", config.per_room, " (at least 1)");
  std::vector<EpisodeSpec> out;
  const int bins = static_cast<int>(edges.size());
  for (int scene = 0; scene < task.scene_count(); ++scene) {
    Rng rng(Rng::stream_seed(config.seed, static_cast<std::uint64_t>(scene)));
    for (int i = 0; i < config.per_room; ++i) {
      EpisodeSpec e;
      if (!try_draw(task, scene, config, i % bins, rng, 2000, e) && !try_draw(task, scene, config, -1, rng, 20000, e))
        fail(task.sim().world(scene).scene.file.string(), ": no start and ", config::name_of(config.goals),
             " goal at least ", edges.front(), " m apart along the floor (episodes' first bin edge)");
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace hernav::task
