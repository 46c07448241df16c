#include "room_layout.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace hernav::scenegen {
namespace {

// Parts that start below this height are obstacles for the agent (the sim's agent_height).
constexpr double kAgentHeight = 1.0;
// Cell size of the planning grid used for connectivity and the start.
constexpr double kPlanCell = 0.06;
constexpr double kEps = 1e-6;
// Positions are rounded to the millimetre, which can push a piece flush with a wall half a
// millimetre into it: allow that much.
constexpr double kWallTolerance = 0.002;

// Turns (x, z) by q quarter turns: the scene file's rotation about y by 90q degrees.
void turn(int q, double x, double z, double& ox, double& oz) {
  switch (((q % 4) + 4) % 4) {
    case 0: ox = x, oz = z; break;
    case 1: ox = z, oz = -x; break;
    case 2: ox = -x, oz = -z; break;
    default: ox = -z, oz = x; break;
  }
}

Box3 place_box(const Box3& local, int q, double px, double pz) {
  double ax, az, bx, bz;
  turn(q, local.x0, local.z0, ax, az);
  turn(q, local.x1, local.z1, bx, bz);
  return {std::min(ax, bx) + px, local.y0, std::min(az, bz) + pz, std::max(ax, bx) + px, local.y1, std::max(az, bz) + pz};
}

bool overlap_xz(const Box3& a, const Box3& b) {
  return a.x0 < b.x1 - kEps && b.x0 < a.x1 - kEps && a.z0 < b.z1 - kEps && b.z0 < a.z1 - kEps;
}
bool overlap(const Box3& a, const Box3& b) { return overlap_xz(a, b) && a.y0 < b.y1 - kEps && b.y0 < a.y1 - kEps; }

double distance_to(const Rect& r, double x, double z) {
  const double dx = std::max({r.x0 - x, 0.0, x - r.x1});
  const double dz = std::max({r.z0 - z, 0.0, z - r.z1});
  return std::sqrt(dx * dx + dz * dz);
}

double round_mm(double v) { return std::round(v * 1000.0) / 1000.0; }

// Labels 4-connected components of `free` cells; returns each cell's label (-1 blocked) and sizes.
std::vector<int> components(const std::vector<char>& free, int nx, int nz, std::vector<int>& sizes) {
  std::vector<int> label(free.size(), -1);
  sizes.clear();
  std::deque<int> queue;
  for (int start = 0; start < nx * nz; ++start) {
    if (!free[start] || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    label[start] = id;
    queue.push_back(start);
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop_front();
      ++sizes[id];
      const int cx = c % nx, cz = c / nx;
      const int next[4][2] = {{cx + 1, cz}, {cx - 1, cz}, {cx, cz + 1}, {cx, cz - 1}};
      for (const auto& n : next) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= nx || n[1] >= nz) continue;
        const int k = n[1] * nx + n[0];
        if (free[k] && label[k] < 0) label[k] = id, queue.push_back(k);
      }
    }
  }
  return label;
}

}  // namespace

Member against_back(std::shared_ptr<const Model> model, double x, double gap) {
  Member m;
  m.z = gap - model->bounds().z0;
  m.x = x;
  m.model = std::move(model);
  return m;
}

RoomLayout::RoomLayout(double width, double depth, double height, double agent_radius, double passage)
    : width_(width), depth_(depth), height_(height), agent_radius_(agent_radius), passage_(passage) {}

void RoomLayout::wall_frame(int wall, double s, double& ox, double& oz, int& q) const {
  switch (wall) {
    case 0: ox = s, oz = -depth_ / 2, q = 0; break;
    case 1: ox = width_ / 2, oz = s, q = 3; break;
    case 2: ox = -s, oz = depth_ / 2, q = 2; break;
    default: ox = -width_ / 2, oz = -s, q = 1; break;
  }
}

void RoomLayout::group_span(const Group& group, double& x0, double& x1) {
  x0 = std::numeric_limits<double>::max(), x1 = -x0;
  for (const Member& m : group) {
    const Box3 b = place_box(m.model->bounds(), m.quarter_turns, m.x, m.z);
    x0 = std::min(x0, b.x0), x1 = std::max(x1, b.x1);
  }
}

std::vector<Placement> RoomLayout::realise(const Group& group, double ox, double oz, int q) const {
  std::vector<Placement> out;
  for (const Member& m : group) {
    Placement p;
    p.model = m.model;
    double dx, dz;
    turn(q, m.x, m.z, dx, dz);
    p.x = round_mm(ox + dx);
    p.y = round_mm(m.y);
    p.z = round_mm(oz + dz);
    p.quarter_turns = ((q + m.quarter_turns) % 4 + 4) % 4;
    p.collide = m.collide;
    p.floor_cover = m.floor_cover;
    Box3 local = m.model->bounds();
    local.y0 += p.y, local.y1 += p.y;
    p.box = place_box(local, p.quarter_turns, p.x, p.z);
    Box3 grown = local;
    grown.x0 -= m.side, grown.x1 += m.side, grown.z0 -= m.back, grown.z1 += m.front;
    p.keepout = place_box(grown, p.quarter_turns, p.x, p.z);
    out.push_back(std::move(p));
  }
  return out;
}

bool RoomLayout::fits(const std::vector<Placement>& candidate) const {
  for (const Placement& c : candidate) {
    const Box3& b = c.box;
    if (b.x0 < -width_ / 2 - kWallTolerance || b.x1 > width_ / 2 + kWallTolerance ||
        b.z0 < -depth_ / 2 - kWallTolerance || b.z1 > depth_ / 2 + kWallTolerance || b.y1 > height_ + kEps)
      return false;
    for (const Placement& e : placements_) {
      if (c.floor_cover || e.floor_cover) {
        if (c.floor_cover && e.floor_cover && overlap_xz(c.box, e.box)) return false;
        continue;
      }
      if (overlap(c.box, e.keepout) || overlap(c.keepout, e.box)) return false;
    }
  }
  return floor_stays_connected(candidate);
}

std::vector<Rect> RoomLayout::obstacles() const {
  std::vector<Rect> out;
  for (const Placement& p : placements_) {
    Box3 low;
    if (!p.collide || !p.model->bounds_below(kAgentHeight - p.y, low)) continue;
    const Box3 b = place_box(low, p.quarter_turns, p.x, p.z);
    out.push_back({b.x0, b.z0, b.x1, b.z1});
  }
  return out;
}

double RoomLayout::clearance_at(double x, double z, const std::vector<Rect>& rects) const {
  double d = std::min({x + width_ / 2, width_ / 2 - x, z + depth_ / 2, depth_ / 2 - z});
  for (const Rect& r : rects) d = std::min(d, distance_to(r, x, z));
  return d;
}

bool RoomLayout::floor_stays_connected(const std::vector<Placement>& candidate) const {
  bool blocks = false;
  for (const Placement& c : candidate) {
    Box3 low;
    blocks = blocks || (c.collide && c.model->bounds_below(kAgentHeight - c.y, low));
  }
  if (!blocks) return true;
  // With the candidate in, the floor that a body of `passage` width can cross must stay one
  // piece (a few cut-off corners are allowed).
  std::vector<Rect> rects = obstacles();
  for (const Placement& c : candidate) {
    Box3 low;
    if (!c.collide || !c.model->bounds_below(kAgentHeight - c.y, low)) continue;
    const Box3 b = place_box(low, c.quarter_turns, c.x, c.z);
    rects.push_back({b.x0, b.z0, b.x1, b.z1});
  }
  const int nx = static_cast<int>(width_ / kPlanCell), nz = static_cast<int>(depth_ / kPlanCell);
  std::vector<char> free(static_cast<std::size_t>(nx * nz));
  int total = 0;
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = -width_ / 2 + (i + 0.5) * width_ / nx, z = -depth_ / 2 + (j + 0.5) * depth_ / nz;
      const bool f = clearance_at(x, z, rects) >= passage_ / 2;
      free[static_cast<std::size_t>(j * nx + i)] = f;
      total += f;
    }
  if (total == 0) return false;
  std::vector<int> sizes;
  components(free, nx, nz, sizes);
  return *std::max_element(sizes.begin(), sizes.end()) >= 0.98 * total;
}

bool RoomLayout::place_at(const Group& group, double x, double z, int q) {
  auto candidate = realise(group, x, z, q);
  if (!fits(candidate)) return false;
  placements_.insert(placements_.end(), candidate.begin(), candidate.end());
  return true;
}

bool RoomLayout::place_on_wall(const Group& group, int wall, double s) {
  double ox, oz;
  int q;
  wall_frame(wall, s, ox, oz, q);
  return place_at(group, ox, oz, q);
}

void RoomLayout::place_unchecked(const Group& group, double x, double z, int q) {
  auto candidate = realise(group, x, z, q);
  placements_.insert(placements_.end(), candidate.begin(), candidate.end());
}

bool RoomLayout::place_on_some_wall(Rng& rng, const Group& group, const std::vector<int>& walls, int tries,
                                    bool corner, int* wall_out, double* s_out) {
  double x0, x1;
  group_span(group, x0, x1);
  for (int t = 0; t < tries; ++t) {
    const int wall = walls[rng.below(walls.size())];
    const double half = wall_length(wall) / 2;
    const double lo = -half - x0 + 0.01, hi = half - x1 - 0.01;
    if (hi < lo) continue;
    const double s = corner ? (rng.chance(0.5) ? lo : hi) : rng.uniform(lo, hi);
    if (place_on_wall(group, wall, s)) {
      if (wall_out) *wall_out = wall;
      if (s_out) *s_out = s;
      return true;
    }
  }
  return false;
}

bool RoomLayout::place_somewhere(Rng& rng, const Group& group, int tries, double wall_margin) {
  Box3 extent{1e9, 0, 1e9, -1e9, 0, -1e9};
  for (const Member& m : group) {
    const Box3 b = place_box(m.model->bounds(), m.quarter_turns, m.x, m.z);
    extent.x0 = std::min(extent.x0, b.x0), extent.z0 = std::min(extent.z0, b.z0);
    extent.x1 = std::max(extent.x1, b.x1), extent.z1 = std::max(extent.z1, b.z1);
  }
  for (int t = 0; t < tries; ++t) {
    const int q = static_cast<int>(rng.below(4));
    const Box3 e = place_box(extent, q, 0, 0);
    const double lo_x = -width_ / 2 + wall_margin - e.x0, hi_x = width_ / 2 - wall_margin - e.x1;
    const double lo_z = -depth_ / 2 + wall_margin - e.z0, hi_z = depth_ / 2 - wall_margin - e.z1;
    if (hi_x < lo_x || hi_z < lo_z) continue;
    const double x = rng.uniform(lo_x, hi_x);
    if (place_at(group, x, rng.uniform(lo_z, hi_z), q)) return true;
  }
  return false;
}

bool RoomLayout::choose_start(double& x, double& z, double& clearance) const {
  const std::vector<Rect> rects = obstacles();
  const int nx = static_cast<int>(width_ / kPlanCell), nz = static_cast<int>(depth_ / kPlanCell);
  std::vector<double> clear(static_cast<std::size_t>(nx * nz));
  std::vector<char> free(clear.size());
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      const auto k = static_cast<std::size_t>(j * nx + i);
      clear[k] = clearance_at(-width_ / 2 + (i + 0.5) * width_ / nx, -depth_ / 2 + (j + 0.5) * depth_ / nz, rects);
      free[k] = clear[k] >= passage_ / 2;
    }
  std::vector<int> sizes;
  const std::vector<int> label = components(free, nx, nz, sizes);
  if (sizes.empty()) return false;
  const int main = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  double best = -1;
  for (std::size_t k = 0; k < clear.size(); ++k) {
    if (label[k] != main || clear[k] <= best) continue;
    best = clear[k];
    x = -width_ / 2 + (static_cast<double>(k % nx) + 0.5) * width_ / nx;
    z = -depth_ / 2 + (static_cast<double>(k / nx) + 0.5) * depth_ / nz;
  }
  x = std::round(x * 100) / 100, z = std::round(z * 100) / 100;
  clearance = clearance_at(x, z, rects);
  return true;
}

int RoomLayout::estimate_reachable(double grid, double sx, double sz) const {
  const std::vector<Rect> rects = obstacles();
  const int i0 = static_cast<int>(std::floor((-width_ / 2 - sx) / grid)), i1 = static_cast<int>(std::ceil((width_ / 2 - sx) / grid));
  const int j0 = static_cast<int>(std::floor((-depth_ / 2 - sz) / grid)), j1 = static_cast<int>(std::ceil((depth_ / 2 - sz) / grid));
  const int nx = i1 - i0 + 1, nz = j1 - j0 + 1;
  auto ok = [&](double x, double z) { return clearance_at(x, z, rects) >= agent_radius_; };
  std::vector<char> seen(static_cast<std::size_t>(nx * nz), 0);
  std::deque<std::pair<int, int>> queue;
  if (!ok(sx, sz)) return 0;
  seen[static_cast<std::size_t>((0 - j0) * nx + (0 - i0))] = 1;
  queue.emplace_back(0, 0);
  int count = 0;
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    ++count;
    const int next[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& n : next) {
      if (n[0] < i0 || n[0] > i1 || n[1] < j0 || n[1] > j1) continue;
      const auto k = static_cast<std::size_t>((n[1] - j0) * nx + (n[0] - i0));
      if (seen[k]) continue;
      const double x = sx + n[0] * grid, z = sz + n[1] * grid;
      // The move sweeps the body from cell to cell: check the midpoint as well.
      if (!ok(x, z) || !ok(sx + (n[0] + i) * grid / 2, sz + (n[1] + j) * grid / 2)) continue;
      seen[k] = 1;
      queue.emplace_back(n[0], n[1]);
    }
  }
  return count;
}

}  // namespace hernav::scenegen
