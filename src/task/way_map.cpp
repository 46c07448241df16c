#include "hernav/task/way_map.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "hernav/core/error.hpp"

namespace hernav::task {
namespace {

constexpr int kFine = 4;          // map cells per grid cell: 4.5 cm on the 18 cm grid
constexpr float kRangeM = 2.5f;   // depth beyond this is not mapped
constexpr float kFloorM = 0.05f;  // points below this are floor
// Heading h's move in grid (i, j) = (x, z) cells: +z, -x, -z, +x (sim/nav_grid.hpp).
constexpr int kStep[4][2] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int positive_mod(int a, int b) { return ((a % b) + b) % b; }

// The map cells (relative to the grid cell the move starts from, whose centre is a map cell's
// corner) whose centre lies ahead of the start and within the agent's radius of the move's path:
// what its body sweeps. Grouped by the cell's offset modulo kFine in both axes, so that a marked
// map cell finds the moves it closes directly.
struct Sweeps {
  std::vector<Eigen::Vector2i> by_residue[4][kFine * kFine];

  explicit Sweeps(const WayGeometry& g) {
    const float cell = g.grid_m / kFine;
    const int span = static_cast<int>(std::ceil((g.radius_m + g.grid_m) / cell)) + 1;
    for (int h = 0; h < 4; ++h)
      for (int i = -span; i <= span; ++i)
        for (int j = -span; j <= span; ++j) {
          const float px = (static_cast<float>(i) + 0.5f) * cell, pz = (static_cast<float>(j) + 0.5f) * cell;
          const float along = px * static_cast<float>(kStep[h][0]) + pz * static_cast<float>(kStep[h][1]);
          if (along <= 0) continue;
          const float t = std::min(along, g.grid_m);
          const float qx = px - t * static_cast<float>(kStep[h][0]), qz = pz - t * static_cast<float>(kStep[h][1]);
          if (std::hypot(qx, qz) <= g.radius_m)
            by_residue[h][positive_mod(i, kFine) * kFine + positive_mod(j, kFine)].push_back({i, j});
        }
  }
};

// The sweeps of the body in `g`, built once per thread and body.
const Sweeps& sweeps_for(const WayGeometry& g) {
  static thread_local std::optional<Sweeps> sweeps;
  static thread_local float grid_m = 0, radius_m = 0;
  if (!sweeps || grid_m != g.grid_m || radius_m != g.radius_m) {
    sweeps.emplace(g);
    grid_m = g.grid_m;
    radius_m = g.radius_m;
  }
  return *sweeps;
}

// Grid cells round the pose within which a move can be closed: the depth range and the body's reach.
int reach_cells(const WayGeometry& g) { return static_cast<int>(std::ceil((kRangeM + g.radius_m + g.grid_m) / g.grid_m)) + 1; }

}  // namespace

WayGeometry way_geometry(const sim::SimConfig& sim) {
  WayGeometry g;
  g.width = sim.camera.width;
  g.height = sim.camera.height;
  g.fov_deg = static_cast<float>(sim.camera.fov_deg);
  g.pitch_deg = static_cast<float>(sim.camera.pitch_deg);
  g.camera_m = static_cast<float>(sim.camera.height_m);
  g.grid_m = static_cast<float>(sim.grid_size);
  g.radius_m = static_cast<float>(sim.agent_radius);
  g.top_m = static_cast<float>(sim.agent_height);
  return g;
}

std::uint16_t encode_move(int di, int dj, int direction) {
  constexpr int side = 2 * kMoveReach + 1;
  static_assert(4 * side * side <= 65536);
  return static_cast<std::uint16_t>(((direction * side) + (dj + kMoveReach)) * side + (di + kMoveReach));
}

void decode_move(std::uint16_t move, int& di, int& dj, int& direction) {
  constexpr int side = 2 * kMoveReach + 1;
  di = move % side - kMoveReach;
  dj = (move / side) % side - kMoveReach;
  direction = move / (side * side);
}

void closed_moves(const float* depth, int heading, const WayGeometry& g, std::vector<std::uint16_t>& out) {
  const int reach = reach_cells(g);
  const int side = 2 * reach + 1;
  if (reach > kMoveReach) fail("rl.map_way: a ", g.grid_m, " m grid is too fine for the map's 2.5 m range");
  const Sweeps& sweep = sweeps_for(g);

  // Each pixel's ray in the camera's frame (right, up, forward = 1); z-depth scales it.
  const float tan_v = std::tan(g.fov_deg * 3.14159265f / 360.0f);
  const float tan_h = tan_v * static_cast<float>(g.width) / static_cast<float>(g.height);
  const float pitch = g.pitch_deg * 3.14159265f / 180.0f, cp = std::cos(pitch), sp = std::sin(pitch);
  const float yaw = static_cast<float>(heading & 3) * 1.57079632679f;
  const float fx = -std::sin(yaw), fz = std::cos(yaw);   // forward
  const float rx = -std::cos(yaw), rz = -std::sin(yaw);  // right hand
  const float cell = g.grid_m / kFine;

  // The marked map cells, each once, relative to the pose's cell centre.
  const int fine_half = static_cast<int>(std::ceil(kRangeM / cell)) + 1;
  const int fine_side = 2 * fine_half + 1;
  static thread_local std::vector<std::uint8_t> marked;
  static thread_local std::vector<std::uint8_t> closed;
  marked.assign(static_cast<std::size_t>(fine_side) * fine_side, 0);
  closed.assign(static_cast<std::size_t>(4) * side * side, 0);
  out.clear();
  for (int y = 0; y < g.height; ++y) {
    const float v = (1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(g.height)) * tan_v;
    for (int x = 0; x < g.width; ++x) {
      const float d = depth[static_cast<std::size_t>(y) * g.width + x];
      if (!(d > 0) || !std::isfinite(d)) continue;
      const float u = (2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(g.width) - 1.0f) * tan_h;
      const float ahead = d * (cp - v * sp), up = g.camera_m + d * (sp + v * cp), across = d * u;
      if (!(up > kFloorM && up < g.top_m) || std::hypot(ahead, across) >= kRangeM) continue;
      const int fi = static_cast<int>(std::floor((ahead * fx + across * rx) / cell));
      const int fj = static_cast<int>(std::floor((ahead * fz + across * rz) / cell));
      if (std::abs(fi) > fine_half || std::abs(fj) > fine_half) continue;
      std::uint8_t& m = marked[static_cast<std::size_t>(fj + fine_half) * fine_side + static_cast<std::size_t>(fi + fine_half)];
      if (m) continue;
      m = 1;
      // The moves whose sweep holds this map cell: f = kFine * c + o for a sweep offset o.
      const int residue = positive_mod(fi, kFine) * kFine + positive_mod(fj, kFine);
      for (int h = 0; h < 4; ++h)
        for (const Eigen::Vector2i& o : sweep.by_residue[h][residue]) {
          const int ci = floor_div(fi - o.x(), kFine), cj = floor_div(fj - o.y(), kFine);
          if (std::abs(ci) > reach || std::abs(cj) > reach) continue;
          std::uint8_t& seen = closed[(static_cast<std::size_t>(h) * side + static_cast<std::size_t>(cj + reach)) * side +
                                      static_cast<std::size_t>(ci + reach)];
          if (!seen) {
            seen = 1;
            out.push_back(encode_move(ci, cj, h));
          }
        }
    }
  }
  std::sort(out.begin(), out.end());
}

int move_direction(int action, int heading) {
  // sim::Action: MoveAhead, RotateLeft, RotateRight, MoveBack, MoveLeft, MoveRight; heading + 1 is
  // the right hand.
  switch (action) {
    case 0: return heading & 3;
    case 3: return (heading + 2) & 3;
    case 4: return (heading + 3) & 3;
    case 5: return (heading + 1) & 3;
    default: return -1;
  }
}

void WayMap::begin(const Eigen::Vector2f& start, float cell_m) {
  if (!(cell_m > 0)) fail("rl.map_way: the cell size is ", cell_m, " m");
  start_ = start;
  cell_m_ = cell_m;
  if (stamps_.empty() || stamp_ == 0xffffffffu) {
    stamps_.assign(static_cast<std::size_t>(kSide) * kSide * 4, 0);
    since_.assign(stamps_.size(), 0);
    stamp_ = 0;
  }
  ++stamp_;
  closures_.clear();
  low_ = high_ = Eigen::Vector2i(0, 0);  // the start's cell
}

void WayMap::restore(const Eigen::Vector2f& start, float cell_m, const std::vector<Closure>& closures) {
  begin(start, cell_m);
  for (const Closure& c : closures) {
    if (c.index >= stamps_.size()) fail("rl.map_way: a closure outside the map");
    stamps_[c.index] = stamp_;
    since_[c.index] = c.since;
  }
}

Eigen::Vector2i WayMap::cell_of(const Eigen::Vector2f& position) const {
  const Eigen::Vector2f d = (position - start_) / cell_m_;
  return {static_cast<int>(std::lround(d.x())), static_cast<int>(std::lround(d.y()))};
}

void WayMap::block(int i, int j, int direction, int step) {
  if (!inside(i, j)) return;
  const std::size_t k = index(i, j, direction);
  if (stamps_[k] == stamp_) return;  // closed already, at an earlier step
  stamps_[k] = stamp_;
  since_[k] = static_cast<std::uint32_t>(step);
  closures_.push_back({static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(step)});
}

void WayMap::stand_in(const Eigen::Vector2f& position) {
  const Eigen::Vector2i c = cell_of(position);
  low_ = low_.cwiseMin(c);
  high_ = high_.cwiseMax(c);
}

void WayMap::see(const Eigen::Vector2f& position, std::span<const std::uint16_t> moves, int step) {
  stand_in(position);
  const Eigen::Vector2i c = cell_of(position);
  for (const std::uint16_t move : moves) {
    int di, dj, direction;
    decode_move(move, di, dj, direction);
    block(c.x() + di, c.y() + dj, direction, step);
  }
}

void WayMap::collided(const Eigen::Vector2f& position, int direction, int step) {
  const Eigen::Vector2i c = cell_of(position);
  block(c.x(), c.y(), direction & 3, step);
}

void WayMap::write_way(const Eigen::Vector2f& position, int heading, const Eigen::Vector2f& goal, float success_m,
                       int now, float* out) {
  std::fill_n(out, kWayInputs, 0.0f);
  const Eigen::Vector2i a = cell_of(position);
  const Eigen::Vector2f g = (goal - start_) / cell_m_;
  const Eigen::Vector2i gc{static_cast<int>(std::lround(g.x())), static_cast<int>(std::lround(g.y()))};
  // The box: the cells stood in, the agent's and the goal's, with room to go round what lies between.
  constexpr int kMargin = 8;
  const int i0 = std::max(-kHalf, std::min({low_.x(), a.x(), gc.x()}) - kMargin);
  const int j0 = std::max(-kHalf, std::min({low_.y(), a.y(), gc.y()}) - kMargin);
  const int i1 = std::min(kHalf, std::max({high_.x(), a.x(), gc.x()}) + kMargin);
  const int j1 = std::min(kHalf, std::max({high_.y(), a.y(), gc.y()}) + kMargin);
  if (!inside(a.x(), a.y()) || i0 > i1 || j0 > j1) {
    out[4] = 1.0f;
    return;
  }
  const int w = i1 - i0 + 1, h = j1 - j0 + 1;
  const auto at = [&](int i, int j) { return (j - j0) * w + (i - i0); };
  const auto in_box = [&](int i, int j) { return i >= i0 && i <= i1 && j >= j0 && j <= j1; };
  moves_to_goal_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), -1);
  queue_.clear();
  // The agent's open neighbours: the search can stop once the nearest of them is settled.
  bool open[4];
  for (int d = 0; d < 4; ++d) {
    const int ni = a.x() + kStep[d][0], nj = a.y() + kStep[d][1];
    open[d] = in_box(ni, nj) && !blocked(index(a.x(), a.y(), d), now);
  }
  int nearest = -1;  // the fewest moves to the goal from an open neighbour, once one is reached
  const auto reached = [&](int i, int j, int moves) {
    moves_to_goal_[static_cast<std::size_t>(at(i, j))] = moves;
    queue_.push_back(at(i, j));
    if (nearest < 0 && (i - a.x()) * (i - a.x()) + (j - a.y()) * (j - a.y()) == 1) {
      const int d = i > a.x() ? 3 : i < a.x() ? 1 : j > a.y() ? 0 : 2;
      if (open[d]) nearest = moves;
    }
  };
  // Within success_m of the goal (a hair more, so that a cell exactly on the radius counts the
  // same whichever way its position was rounded).
  const float radius = success_m / cell_m_ + 1e-3f;
  const int r = static_cast<int>(std::ceil(radius)) + 1;
  for (int j = std::max(j0, gc.y() - r); j <= std::min(j1, gc.y() + r); ++j)
    for (int i = std::max(i0, gc.x() - r); i <= std::min(i1, gc.x() + r); ++i)
      if (std::hypot(static_cast<float>(i) - g.x(), static_cast<float>(j) - g.y()) <= radius) reached(i, j, 0);
  // Breadth first: a cell's count is final when it is reached. Every cell with `nearest` moves
  // or fewer has been reached once the cells being expanded have that many.
  for (std::size_t q = 0; q < queue_.size(); ++q) {
    const int here = queue_[q];
    const int moves = moves_to_goal_[static_cast<std::size_t>(here)];
    if (nearest >= 0 && moves >= nearest) break;
    const int i = i0 + here % w, j = j0 + here / w;
    for (int d = 0; d < 4; ++d) {
      const int pi = i - kStep[d][0], pj = j - kStep[d][1];  // a cell whose move in direction d arrives here
      if (!in_box(pi, pj) || moves_to_goal_[static_cast<std::size_t>(at(pi, pj))] >= 0 || blocked(index(pi, pj, d), now))
        continue;
      reached(pi, pj, moves + 1);
    }
  }
  int best = -1, best_moves = 0;
  for (const int turn : {0, 1, 3, 2}) {  // ahead, right, left, behind
    const int d = (heading + turn) & 3;
    if (!open[d]) continue;
    const int m = moves_to_goal_[static_cast<std::size_t>(at(a.x() + kStep[d][0], a.y() + kStep[d][1]))];
    if (m >= 0 && (best < 0 || m < best_moves)) best = turn, best_moves = m;
  }
  out[best < 0 ? 4 : best] = 1.0f;
}

}  // namespace hernav::task
