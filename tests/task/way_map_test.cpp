// The map's way: moves round what the map holds blocked by the shortest way, says when it knows
// none, and the depth image's closed moves agree with what the simulator says when a move is made.
#include <gtest/gtest.h>

#include <vector>

#include "hernav/core/error.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/task/observation.hpp"
#include "hernav/task/way_map.hpp"
#include "../sim/sim_test_support.hpp"

namespace hernav {
namespace {

constexpr float kCell = 0.18f;
constexpr float kSuccess = 0.36f;  // two cells

// The way's choice: 0 ahead, 1 right, 2 behind, 3 left, 4 none known.
int way_of(task::WayMap& map, Eigen::Vector2i cell, int heading, Eigen::Vector2i goal, int now = 9) {
  float out[task::kWayInputs];
  map.write_way(kCell * cell.cast<float>(), heading, kCell * goal.cast<float>(), kSuccess, now, out);
  int chosen = -1, ones = 0;
  for (int k = 0; k < task::kWayInputs; ++k) {
    EXPECT_TRUE(out[k] == 0.0f || out[k] == 1.0f) << k;
    if (out[k] == 1.0f) chosen = k, ++ones;
  }
  EXPECT_EQ(ones, 1) << "a one-hot";
  return chosen;
}

// A wall of blocked moves in direction `direction` from the cells i0..i1 of row j.
void block_row(task::WayMap& map, int i0, int i1, int j, int direction) {
  std::vector<std::uint16_t> moves;
  for (int i = i0; i <= i1; ++i) moves.push_back(task::encode_move(i, j, direction));
  map.see({0, 0}, moves, 0);
}

TEST(WayMap, AnOpenMapLeadsStraightAndTheWayTurnsWithTheHeading) {
  task::WayMap map;
  map.begin({0, 0}, kCell);
  map.see({0, 0}, {}, 0);
  // Heading 0 looks along +z; its right hand is heading 1 (-x).
  EXPECT_EQ(way_of(map, {0, 0}, 0, {0, 8}), 0) << "the goal ahead";
  EXPECT_EQ(way_of(map, {0, 0}, 0, {0, -8}), 2) << "the goal behind";
  EXPECT_EQ(way_of(map, {0, 0}, 0, {-8, 0}), 1) << "the goal to the right (-x)";
  EXPECT_EQ(way_of(map, {0, 0}, 0, {8, 0}), 3) << "the goal to the left (+x)";
  EXPECT_EQ(way_of(map, {0, 0}, 1, {-8, 0}), 0) << "facing -x, that goal is ahead";
}

TEST(WayMap, AWallIsWalkedRoundOnItsShorterSide) {
  task::WayMap map;
  map.begin({0, 0}, kCell);
  // Moves along +z out of the agent's row blocked from x = -6 to x = 1: going round by +x (the
  // agent's left, facing +z) is 2 columns away, by -x 7.
  block_row(map, -6, 1, 0, 0);
  EXPECT_EQ(way_of(map, {0, 0}, 0, {0, 8}), 3);
  // Mirrored: the wall's short end is on the right.
  task::WayMap mirrored;
  mirrored.begin({0, 0}, kCell);
  block_row(mirrored, -1, 6, 0, 0);
  EXPECT_EQ(way_of(mirrored, {0, 0}, 0, {0, 8}), 1);
}

TEST(WayMap, AMoveThatCollidedIsClosedAndAnEnclosedAgentKnowsNoWay) {
  task::WayMap map;
  map.begin({0, 0}, kCell);
  map.collided({0, 0}, 0, 1);
  const int way = way_of(map, {0, 0}, 0, {0, 8});
  EXPECT_TRUE(way == 1 || way == 3) << "round the collided move, got " << way;
  for (int d = 1; d < 4; ++d) map.collided({0, 0}, d, 5);
  EXPECT_EQ(way_of(map, {0, 0}, 0, {0, 8}), 4) << "every move out closed";
  EXPECT_EQ(way_of(map, {0, 0}, 0, {0, 8}, 4), way) << "the map at step 4 has only the first collision";
  EXPECT_EQ(way_of(map, {0, 0}, 0, {0, 8}, 0), 0) << "and at step 0 none";
  // The closures restore the same map, step by step.
  task::WayMap restored;
  restored.restore({0, 0}, kCell, map.closures());
  EXPECT_EQ(way_of(restored, {0, 0}, 0, {0, 8}, 4), way);
  EXPECT_EQ(way_of(restored, {0, 0}, 0, {0, 8}), 4);
  // begin() forgets the last episode's map.
  map.begin({0, 0}, kCell);
  EXPECT_EQ(way_of(map, {0, 0}, 0, {0, 8}), 0);
}

TEST(WayMap, MovesEncodeRelativeCellsAndActionsTheirDirections) {
  for (const auto& [i, j, d] : std::vector<std::tuple<int, int, int>>{{0, 0, 0}, {-5, 7, 3}, {63, -63, 2}}) {
    int di, dj, direction;
    task::decode_move(task::encode_move(i, j, d), di, dj, direction);
    EXPECT_EQ(std::tuple(di, dj, direction), std::tuple(i, j, d));
  }
  EXPECT_EQ(task::move_direction(0, 3), 3) << "MoveAhead along the heading";
  EXPECT_EQ(task::move_direction(3, 3), 1) << "MoveBack";
  EXPECT_EQ(task::move_direction(5, 0), 1) << "MoveRight: the right hand is the next heading";
  EXPECT_EQ(task::move_direction(1, 0), -1) << "a turn moves nowhere";
}

TEST(ClosedMoves, TheDepthImageClosesTheMovesTheSimulatorBlocks) {
  // Every pose of the bundled living room with the camera 45 degrees down: is the move ahead
  // closed, against whether the grid lets it through.
  sim::SimConfig config;
  config.scenes = {config::Path{test::default_scene().string()}};
  config.camera.width = config.camera.height = 64;
  config.camera.pitch_deg = -45;
  config.camera.depth = true;
  sim::Env env(config);
  const sim::NavGrid& grid = *env.world(0).grid;
  const task::WayGeometry geometry = task::way_geometry(config);
  int true_closed = 0, false_closed = 0, missed = 0, open = 0;
  std::vector<std::uint16_t> moves;
  std::vector<int> poses;
  for (int p = 0; p < grid.pose_count(); ++p) poses.push_back(p);
  const std::vector<sim::FrameView> views = env.frames(0).frames(poses);
  for (int p = 0; p < grid.pose_count(); ++p) {
    const int heading = sim::NavGrid::pose_heading(p);
    task::closed_moves(views[static_cast<std::size_t>(p)].depth, heading, geometry, moves);
    const bool closed = std::binary_search(moves.begin(), moves.end(), task::encode_move(0, 0, heading));
    const bool blocked = grid.neighbour(sim::NavGrid::pose_cell(p), heading) < 0;
    (closed ? (blocked ? true_closed : false_closed) : (blocked ? missed : open))++;
  }
  ASSERT_GT(true_closed + missed, 100) << "the room has walls and furniture to run into";
  const double recall = double(true_closed) / (true_closed + missed);
  const double precision = double(true_closed) / (true_closed + false_closed);
  EXPECT_GT(recall, 0.8) << true_closed << " closed of " << true_closed + missed << " blocked";
  EXPECT_GT(precision, 0.9) << true_closed << " blocked of " << true_closed + false_closed << " closed";
  EXPECT_GT(open, 0);
}

TEST(ClosedMoves, ALatentTableKeepsEachPosesMovesAndRefusesAMismatch) {
  task::LatentTable table(1);
  table.add_scene(2);
  EXPECT_FALSE(table.has_closed_moves());
  EXPECT_THROW(table.closed_moves(0, 0), Error);
  EXPECT_THROW(table.set_closed_moves(0, {0, 1}, {7}), Error) << "two poses need three starts";
  table.set_closed_moves(0, {0, 1, 3}, {7, 8, 9});
  ASSERT_TRUE(table.has_closed_moves());
  EXPECT_EQ(std::vector<std::uint16_t>(table.closed_moves(0, 1).begin(), table.closed_moves(0, 1).end()),
            (std::vector<std::uint16_t>{8, 9}));
}

}  // namespace
}  // namespace hernav
