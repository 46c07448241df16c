#include "hernav/task/observation.hpp"

#include <algorithm>
#include <cmath>

#include "hernav/core/error.hpp"

namespace hernav::task {

int LatentTable::add_scene(int poses) {
  codes_.emplace_back(static_cast<std::size_t>(poses) * static_cast<std::size_t>(dim_), 0.0f);
  return static_cast<int>(codes_.size()) - 1;
}

void LatentTable::set_closed_moves(int scene, std::vector<std::uint32_t> starts, std::vector<std::uint16_t> moves) {
  if (scene < 0 || scene >= scenes()) fail("latent table: no scene ", scene);
  if (starts.size() != static_cast<std::size_t>(poses(scene)) + 1 || starts.back() != moves.size())
    fail("latent table: scene ", scene, "'s closed moves do not match its ", poses(scene), " poses");
  closed_.resize(static_cast<std::size_t>(scenes()));
  closed_[static_cast<std::size_t>(scene)] = ClosedMoves{std::move(starts), std::move(moves)};
}

std::span<const std::uint16_t> LatentTable::closed_moves(int scene, int pose) const {
  if (scene < 0 || static_cast<std::size_t>(scene) >= closed_.size() || closed_[static_cast<std::size_t>(scene)].starts.empty())
    fail("latent table: scene ", scene, " has no closed moves (rl.map_way)");
  const ClosedMoves& c = closed_[static_cast<std::size_t>(scene)];
  const auto p = static_cast<std::size_t>(pose);
  return {c.moves.data() + c.starts[p], c.starts[p + 1] - c.starts[p]};
}

LatentTable join_columns(const LatentTable& a, const LatentTable& b) {
  if (a.scenes() != b.scenes()) fail("latent tables: ", a.scenes(), " scenes against ", b.scenes());
  LatentTable joined(a.dim() + b.dim());
  for (int s = 0; s < a.scenes(); ++s) {
    if (a.poses(s) != b.poses(s)) fail("latent tables: scene ", s, " has ", a.poses(s), " poses against ", b.poses(s));
    const int index = joined.add_scene(a.poses(s));
    for (int p = 0; p < a.poses(s); ++p) {
      float* out = std::copy_n(a.code(s, p), a.dim(), joined.code(index, p));
      std::copy_n(b.code(s, p), b.dim(), out);
    }
  }
  return joined;
}

namespace {

// Heading h looks along (-sin yaw, cos yaw) in (x, z), yaw = h quarter turns; its right hand is
// the next heading's direction, (-cos yaw, -sin yaw) (sim/nav_grid.cpp's steps).
Eigen::Vector2f heading_direction(int heading) {
  const float yaw = static_cast<float>(heading & 3) * 1.57079632679f;
  return {-std::sin(yaw), std::cos(yaw)};
}

}  // namespace

void write_visits(const Eigen::Vector2f* path, int count, int heading, float cell_m, float* out) {
  if (count < 1) fail("visit memory: an empty path");
  if (!(cell_m > 0)) fail("visit memory: the cell size is ", cell_m, " m");
  const Eigen::Vector2f here = path[count - 1];
  const float half = 0.5f * cell_m;
  // Entries into the cell at `centre`: steps in it whose previous step was elsewhere (turning on
  // the spot is one visit).
  const auto entries = [&](const Eigen::Vector2f& centre, int upto) {
    int n = 0;
    bool inside = false;
    for (int t = 0; t < upto; ++t) {
      const bool now = (path[t] - centre).cwiseAbs().maxCoeff() < half;
      n += now && !inside;
      inside = now;
    }
    return n;
  };
  const auto squash = [](int n) { return static_cast<float>(std::min(n, kVisitCap)) / static_cast<float>(kVisitCap); };
  *out++ = squash(entries(here, count) - 1);  // the visit now is not a memory
  for (int turn = 0; turn < 4; ++turn) *out++ = squash(entries(here + cell_m * heading_direction(heading + turn), count));
}

void write_observation(const ObservationLayout& layout, const float* latent, const Eigen::Vector2f& position,
                       int heading, const Eigen::Vector2f& goal, int previous_action, float* out, const float* visits,
                       const float* way) {
  out = layout.image ? std::copy(latent, latent + layout.latent, out) : std::fill_n(out, layout.latent, 0.0f);
  out = std::copy(latent + layout.latent, latent + layout.latent + layout.depth, out);  // blind keeps its depth
  if (layout.visits > 0) {
    if (!visits) fail("observation: this agent has the visit memory (rl.visit_memory) but no path was given");
    out = std::copy_n(visits, layout.visits, out);
  }
  if (layout.way > 0) {
    if (!way) fail("observation: this agent has the map's way (rl.map_way) but none was given");
    out = std::copy_n(way, layout.way, out);
  }
  if (layout.position) {
    *out++ = position.x();
    *out++ = position.y();
  }
  if (layout.goal_frame == GoalFrame::world) {
    *out++ = goal.x();
    *out++ = goal.y();
  } else {
    const Eigen::Vector2f look = heading_direction(heading);
    const float s = -look.x(), c = look.y();
    const Eigen::Vector2f to_goal = goal - position;
    const float ahead = -s * to_goal.x() + c * to_goal.y(), right = -c * to_goal.x() - s * to_goal.y();
    const float distance = to_goal.norm();
    *out++ = distance;
    *out++ = distance > 0 ? right / distance : 0.0f;  // sine of the bearing, positive to the right
    *out++ = distance > 0 ? ahead / distance : 1.0f;  // cosine: 1 straight ahead
    *out++ = s;
    *out++ = c;
  }
  std::fill(out, out + layout.actions, 0.0f);
  if (previous_action >= 0 && previous_action < layout.actions) out[previous_action] = 1.0f;
}

}  // namespace hernav::task
