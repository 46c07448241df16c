// The task's sensors: what the agent sees at each step (thesis §3.2.2) — the frozen encoder's
// latent code of the frame (and the depth strip, depth_strip.hpp), the visit memory (below), the
// agent's position (for `images_and_positions`), the episode's goal, and the previous action as a
// one-hot. NavTask::observe (acting) and the replay build it with the same function, so a new
// input is one change here.
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <vector>

#include "hernav/core/config_schema.hpp"

namespace hernav::task {

// How the goal enters (rl.goal_frame): world, the thesis's absolute (x, z) of the goal; agent,
// PointNav's "GPS + compass": the goal's distance and the sine and cosine of its bearing from the
// agent's heading, then the sine and cosine of the heading itself.
enum class GoalFrame { world, agent };
constexpr auto enum_names(GoalFrame) {
  return config::names<GoalFrame>({{GoalFrame::world, "world"}, {GoalFrame::agent, "agent"}});
}
constexpr int goal_input_size(GoalFrame frame) { return frame == GoalFrame::agent ? 5 : 2; }

// The visit memory (rl.visit_memory): how often this episode has been in the agent's cell before, and
// how often it entered each of the four cells around it (ahead, right, behind, left of its heading),
// each capped at kVisitCap and divided by it. The LSTM's memory is a few steps; this tells it where
// it has been, so that it can leave a loop.
constexpr int kVisitInputs = 5;
constexpr int kVisitCap = 3;

struct ObservationLayout {
  int latent = 512;
  bool position = true;  // false: images only
  int actions = 3;
  GoalFrame goal_frame = GoalFrame::world;
  bool image = true;  // false: the code's place holds zeros (a blind reference agent)
  int depth = 0;      // the depth strip's numbers, after the code in the same table row
  int visits = 0;     // kVisitInputs with the visit memory, after the depth strip
  float cell_m = 0;   // the grid's cell size (sim.grid_size): which positions share a cell
  int way = 0;        // kWayInputs with the map's way (way_map.hpp), after the visit memory
  float success_m = 0;  // task.success_distance: where the way leads
  int size() const { return latent + depth + visits + way + (position ? 2 : 0) + goal_input_size(goal_frame) + actions; }
};

// Latent codes by (scene, pose): each reachable pose is encoded once per training run. With the
// map's way, each pose also keeps the moves its depth image shows blocked (way_map.hpp).
class LatentTable {
 public:
  explicit LatentTable(int dim) : dim_(dim) {}
  // Adds a scene with `poses` codes, zero until written; returns its index.
  int add_scene(int poses);
  float* code(int scene, int pose) { return &codes_[static_cast<std::size_t>(scene)][static_cast<std::size_t>(pose) * static_cast<std::size_t>(dim_)]; }
  const float* code(int scene, int pose) const {
    return &codes_[static_cast<std::size_t>(scene)][static_cast<std::size_t>(pose) * static_cast<std::size_t>(dim_)];
  }
  int dim() const { return dim_; }
  int scenes() const { return static_cast<int>(codes_.size()); }
  int poses(int scene) const { return static_cast<int>(codes_[static_cast<std::size_t>(scene)].size()) / std::max(1, dim_); }

  // Scene s's closed moves: pose p's are moves[starts[p] .. starts[p + 1]) (poses + 1 starts).
  void set_closed_moves(int scene, std::vector<std::uint32_t> starts, std::vector<std::uint16_t> moves);
  bool has_closed_moves() const { return !closed_.empty(); }
  std::span<const std::uint16_t> closed_moves(int scene, int pose) const;

 private:
  struct ClosedMoves {
    std::vector<std::uint32_t> starts;
    std::vector<std::uint16_t> moves;
  };
  int dim_;
  std::vector<std::vector<float>> codes_;
  std::vector<ClosedMoves> closed_;  // per scene, when set
};

// Each pose's entry of `a` followed by its entry of `b` (an Error unless both hold the same
// scenes and poses): the image code, then the depth strip. Closed moves are not carried: they
// join a table last (rl::with_closed_moves).
LatentTable join_columns(const LatentTable& a, const LatentTable& b);

// The visit memory's kVisitInputs numbers into `out`: `path` holds the agent's positions at each step of
// the episode so far, `count` of them, the last one where it stands now, looking along `heading`.
void write_visits(const Eigen::Vector2f* path, int count, int heading, float cell_m, float* out);

// Writes one observation (layout.size() floats) into `out`: `latent` holds the pose's code and
// then its depth strip (layout.latent + layout.depth floats); `heading` is the grid's (0..3, a
// quarter turn each, sim/nav_grid.hpp), used by the agent frame and the visit memory;
// `visits` the visit memory's numbers (write_visits) and `way` the map's way (WayMap::write_way),
// each needed when the layout has them.
void write_observation(const ObservationLayout& layout, const float* latent, const Eigen::Vector2f& position,
                       int heading, const Eigen::Vector2f& goal, int previous_action, float* out,
                       const float* visits = nullptr, const float* way = nullptr);

}  // namespace hernav::task
