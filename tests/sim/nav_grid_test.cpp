// The grid: reachable cells by flood fill, blocked moves, turns.
#include <gtest/gtest.h>

#include "hernav/sim/scene_world.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

using sim::Action;
using sim::NavGrid;

class NavGridTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { world_ = sim::load_scene_world(test::small_room(), test::small_room_config()); }
  static std::shared_ptr<const sim::SceneWorld> world_;
  const NavGrid& grid() const { return *world_->grid; }
};
std::shared_ptr<const sim::SceneWorld> NavGridTest::world_;

TEST_F(NavGridTest, ReachableCountIsStable) {
  // 2.4 m room, 0.15 m agent radius, 0.18 m grid from (-0.72, -0.72), minus the crate's
  // surroundings. A change here means collision or flood fill behaves differently.
  EXPECT_EQ(grid().cell_count(), 99);
  EXPECT_EQ(grid().pose_count(), 4 * 99);
}

TEST_F(NavGridTest, CellsStayClearOfWallsAndCrate) {
  for (int c = 0; c < grid().cell_count(); ++c) {
    const Eigen::Vector2d p = grid().position(c);
    EXPECT_LE(std::abs(p.x()), 1.2 - 0.15 + 1e-6);
    EXPECT_LE(std::abs(p.y()), 1.2 - 0.15 + 1e-6);
    // Distance from the cell centre to the crate's footprint [0.3, 0.8]^2 exceeds the radius.
    const Eigen::Vector2d nearest = p.cwiseMax(Eigen::Vector2d(0.3, 0.3)).cwiseMin(Eigen::Vector2d(0.8, 0.8));
    EXPECT_GE((p - nearest).norm(), 0.15) << p.transpose();
    EXPECT_FALSE(world_->collision->overlaps(p));
  }
}

TEST_F(NavGridTest, MovingIntoAWallFailsAndStays) {
  // From the start (-0.72, -0.72) facing -x (heading 1): one cell free (x = -0.90), then the
  // west wall's face at x = -1.2 is closer than the agent's radius from x = -1.08.
  int pose = NavGrid::pose_index(grid().start_cell(), 1);
  const auto t = grid().apply(pose, Action::MoveAhead);
  ASSERT_FALSE(t.collided);
  pose = t.pose;
  EXPECT_NEAR(grid().position(NavGrid::pose_cell(pose)).x(), -0.90, 1e-9);
  const auto blocked = grid().apply(pose, Action::MoveAhead);
  EXPECT_TRUE(blocked.collided);
  EXPECT_EQ(blocked.pose, pose);
}

TEST_F(NavGridTest, FourTurnsReturnToTheStartHeading) {
  const int start = NavGrid::pose_index(grid().start_cell(), 2);
  for (const Action turn : {Action::RotateLeft, Action::RotateRight}) {
    int pose = start;
    for (int k = 0; k < 4; ++k) {
      const auto t = grid().apply(pose, turn);
      EXPECT_FALSE(t.collided);
      EXPECT_EQ(NavGrid::pose_cell(t.pose), grid().start_cell());
      EXPECT_NE(t.pose, pose);
      pose = t.pose;
    }
    EXPECT_EQ(pose, start);
  }
}

TEST_F(NavGridTest, SidewaysAndBackMovesFollowTheHeading) {
  const int cell = grid().start_cell();
  const Eigen::Vector2d p = grid().position(cell);
  // Heading 0 looks along +z; right is -x in a right-handed world with y up.
  const int pose = NavGrid::pose_index(cell, 0);
  const auto ahead = grid().apply(pose, Action::MoveAhead);
  const auto back = grid().apply(pose, Action::MoveBack);
  const auto right = grid().apply(pose, Action::MoveRight);
  const auto left = grid().apply(pose, Action::MoveLeft);
  EXPECT_NEAR((grid().position(NavGrid::pose_cell(ahead.pose)) - p).y(), 0.18, 1e-9);
  EXPECT_NEAR((grid().position(NavGrid::pose_cell(back.pose)) - p).y(), -0.18, 1e-9);
  EXPECT_NEAR((grid().position(NavGrid::pose_cell(right.pose)) - p).x(), -0.18, 1e-9);
  EXPECT_NEAR((grid().position(NavGrid::pose_cell(left.pose)) - p).x(), 0.18, 1e-9);
  for (const auto& t : {ahead, back, right, left}) EXPECT_EQ(NavGrid::pose_heading(t.pose), 0);
}

TEST_F(NavGridTest, NeighboursAreSymmetric) {
  for (int c = 0; c < grid().cell_count(); ++c)
    for (int d = 0; d < sim::kHeadings; ++d) {
      const int n = grid().neighbour(c, d);
      if (n >= 0) {
        EXPECT_EQ(grid().neighbour(n, (d + 2) % 4), c);
      }
    }
}

}  // namespace
}  // namespace hernav
