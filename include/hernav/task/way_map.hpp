// The map's way (rl.map_way): a map of what the episode's depth images showed, and the next move
// on the shortest way over it to the goal, as the agent's input. The learned agents of
// experiments/generalisation/ saw obstacles but did not find the way round them in rooms they
// never saw; the same map with a breadth-first search (map_planner.py) did. Two halves:
// - per pose, once (like the depth strip): the grid moves near the pose that its depth image
//   shows blocked (closed_moves), kept in the LatentTable beside the pose's code;
// - per observation: their union over the episode's poses so far, with the moves that collided,
//   searched from the goal (WayMap). Acting, the replay (for HER's relabelled goals too) and the
//   Python policy build it with these functions, from positions relative to the episode's start.
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

#include "hernav/sim/sim_config.hpp"

namespace hernav::task {

// The way's inputs: a one-hot of the neighbouring cell to move to (ahead, right, behind, left of
// the heading), then 1 when the map knows no way to the goal.
constexpr int kWayInputs = 5;

// What turns a depth image into blocked moves: the camera (sim.camera) and the agent's body and grid.
struct WayGeometry {
  int width = 64, height = 64;  // the depth image
  float fov_deg = 90;           // vertical
  float pitch_deg = 0;          // positive looks up
  float camera_m = 0.9f;        // camera height
  float grid_m = 0.18f;         // one move
  float radius_m = 0.15f;       // the agent's cylinder
  float top_m = 1.0f;           // the agent's height: points above it do not block
};
WayGeometry way_geometry(const sim::SimConfig& sim);

// The moves that the depth image (width x height z-depths in metres, top row first) of an agent
// standing at a cell centre looking along `heading` shows blocked: a move is blocked when a point
// of the image between 5 cm and the agent's height, nearer than 2.5 m, lies in a 4.5 cm map cell
// whose centre is ahead of the move's start and within the agent's radius of its path (the
// body's sweep). Each move is one number (encode_move) relative to the pose's cell; `out` is
// replaced, sorted.
void closed_moves(const float* depth, int heading, const WayGeometry& geometry, std::vector<std::uint16_t>& out);

// A move from the cell (di, dj) grid cells from the pose's (|di|, |dj| <= kMoveReach) in world
// direction `direction` (a heading: +z, -x, -z, +x), as one number, and back.
constexpr int kMoveReach = 63;
std::uint16_t encode_move(int di, int dj, int direction);
void decode_move(std::uint16_t move, int& di, int& dj, int& direction);

// The world direction (a heading) an action of sim::Action moves the agent in from `heading`, or
// -1 for a turn. STOP is no sim::Action: ask the task's rules first.
int move_direction(int action, int heading);

// The episode's map: blocked moves in a square of grid cells round its start, each with the step
// that closed it, and the cells it has stood in.
class WayMap {
 public:
  // A closed move (its place in the map) and the step of the episode it closed at.
  struct Closure {
    std::uint32_t index;
    std::uint32_t since;
  };

  // An empty map for an episode that starts at `start` (a cell centre) on a grid of `cell_m`.
  void begin(const Eigen::Vector2f& start, float cell_m);
  // At step `step` the agent stands at `position` (a cell centre): the cell joins the cells it has
  // stood in and its pose's closed_moves join the map.
  void see(const Eigen::Vector2f& position, std::span<const std::uint16_t> moves, int step);
  // A move in world direction `direction` from `position` collided; the map knows it from `step` on.
  void collided(const Eigen::Vector2f& position, int direction, int step);
  // The way's kWayInputs numbers for an agent at `position` looking along `heading`, towards the
  // cells within `success_m` of `goal`, with the map as it stood at step `now`: a breadth-first
  // search over the open moves of a box round the cells stood in and the goal; unseen space counts
  // as open. Ties: ahead, right, left, behind.
  void write_way(const Eigen::Vector2f& position, int heading, const Eigen::Vector2f& goal, float success_m, int now,
                 float* out);

  // The replay's shortcut: a whole episode's closures, kept once, make the map of any step again
  // with restore() and then stand_in() for each step's cell up to it. closures() lists the moves
  // closed since begin() or restore(), so a restored map's own list starts empty.
  const std::vector<Closure>& closures() const { return closures_; }
  void restore(const Eigen::Vector2f& start, float cell_m, const std::vector<Closure>& closures);
  void stand_in(const Eigen::Vector2f& position);

 private:
  static constexpr int kHalf = 64;  // cells mapped on each side of the start
  static constexpr int kSide = 2 * kHalf + 1;
  Eigen::Vector2i cell_of(const Eigen::Vector2f& position) const;
  bool inside(int i, int j) const { return i >= -kHalf && i <= kHalf && j >= -kHalf && j <= kHalf; }
  std::size_t index(int i, int j, int direction) const {
    return (static_cast<std::size_t>(j + kHalf) * kSide + static_cast<std::size_t>(i + kHalf)) * 4 + static_cast<std::size_t>(direction);
  }
  bool blocked(std::size_t k, int now) const { return stamps_[k] == stamp_ && since_[k] <= static_cast<std::uint32_t>(now); }
  void block(int i, int j, int direction, int step);

  Eigen::Vector2f start_{0, 0};
  float cell_m_ = 1;
  // A move is closed when its stamp is this episode's: begin() clears the map by counting on.
  std::vector<std::uint32_t> stamps_, since_;
  std::uint32_t stamp_ = 0;
  std::vector<Closure> closures_;  // this episode's, in the order they closed
  Eigen::Vector2i low_{0, 0}, high_{0, 0};  // the cells stood in
  std::vector<std::int32_t> moves_to_goal_;  // the search's scratch
  std::vector<int> queue_;
};

}  // namespace hernav::task
