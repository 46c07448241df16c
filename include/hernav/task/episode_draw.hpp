// Evaluation episodes drawn once for a set of rooms, after Habitat's PointNav datasets at our
// rooms' scale: a minimum geodesic distance, and within every room the same number of episodes
// in each distance bin (as far as the room allows), so a small room and a large one ask
// comparable questions. Near-straight episodes (geodesic / Euclidean < 1.1) are kept and counted:
// Habitat drops most of them, we report the others as a bin of their own.
#pragma once
#include <cstdint>
#include <vector>

#include "hernav/task/episode.hpp"
#include "hernav/task/goal_split.hpp"
#include "hernav/task/nav_task.hpp"

namespace hernav::task {

struct EpisodeDrawConfig {
  int per_room = 5;
  // Geodesic distance bins in metres: bin k holds [edges[k], edges[k + 1]), the last is open;
  // the first edge is the minimum geodesic distance.
  std::vector<double> bin_edges_m{1.0, 2.0, 3.0};
  std::uint64_t seed = 1;
  GoalSet goals = GoalSet::any;
};

// The geodesic / Euclidean ratio from which an episode counts as one that needs a detour.
constexpr double kDetourRatio = 1.1;

// The bin of a geodesic distance (-1 below the first edge).
int distance_bin(const std::vector<double>& edges, double geodesic_m);

// per_room episodes in every room of `task`, room by room; room r's come from a stream of its
// own (Rng::stream_seed(seed, r)), so adding rooms does not change the others'. Episode i of a
// room aims at bin i mod bins; when the room has no such pair of cells, at any bin. An Error
// names the room when no start and goal are far enough apart, or the edges are not increasing.
std::vector<EpisodeSpec> draw_episode_set(const NavTask& task, const EpisodeDrawConfig& config);

}  // namespace hernav::task
