#include "room_layout.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace hernav::scenegen {
namespace {

std::shared_ptr<const Model> block(double w, double d, double h) {
  Model m("block");
  m.box(Material{"m", {1, 1, 1}, ""}, Box3{-w / 2, 0, -d / 2, w / 2, h, d / 2});
  return std::make_shared<const Model>(std::move(m));
}

TEST(RoomLayout, EmptyRoomReachesEveryCellClearOfTheWalls) {
  const RoomLayout room(3.6, 3.6, 2.5, 0.15, 0.5);
  // Cells within 1.65 m of the centre on each axis: 19 x 19.
  EXPECT_EQ(room.estimate_reachable(0.18, 0.0, 0.0), 19 * 19);
  double x = 9, z = 9, clearance = 0;
  ASSERT_TRUE(room.choose_start(x, z, clearance));
  EXPECT_NEAR(x, 0.0, 0.05);
  EXPECT_NEAR(z, 0.0, 0.05);
  EXPECT_NEAR(clearance, 1.8, 0.05);
}

TEST(RoomLayout, RejectsOverlapsAndBlockedFronts) {
  RoomLayout room(4.0, 4.0, 2.5, 0.15, 0.5);
  Member cupboard = against_back(block(1.0, 0.5, 2.0));
  cupboard.front = 0.6;
  ASSERT_TRUE(room.place_on_wall({cupboard}, 0, 0.0));
  EXPECT_EQ(room.placements()[0].quarter_turns, 0);
  EXPECT_NEAR(room.placements()[0].z, -2.0 + 0.01 + 0.25, 1e-9);
  EXPECT_FALSE(room.place_on_wall({cupboard}, 0, 0.5)) << "overlaps the first";
  // A low box in the first one's front clearance is refused; elsewhere it fits.
  EXPECT_FALSE(room.place_at({Member{block(0.4, 0.4, 0.4)}}, 0.0, -1.0, 0));
  EXPECT_TRUE(room.place_at({Member{block(0.4, 0.4, 0.4)}}, 0.0, 0.5, 1));
  EXPECT_TRUE(room.place_on_wall({cupboard}, 1, 0.0));
  const Placement& turned = room.placements().back();
  EXPECT_EQ(turned.quarter_turns, 3);  // its front faces -x, into the room
  EXPECT_NEAR(turned.x, 2.0 - 0.01 - 0.25, 1e-9);
  EXPECT_NEAR(turned.box.z1 - turned.box.z0, 1.0, 1e-9);
}

TEST(RoomLayout, KeepsTheFloorInOnePiece) {
  RoomLayout room(4.0, 4.0, 2.5, 0.15, 0.5);
  // A counter across the room with a 0.3 m gap at one end would cut the room in two.
  EXPECT_FALSE(room.place_at({Member{block(3.7, 0.6, 0.9)}}, -0.15, 0.0, 0));
  // With a 1 m gap it stays connected.
  EXPECT_TRUE(room.place_at({Member{block(3.0, 0.6, 0.9)}}, -0.5, 0.0, 0));
  // Above the agent's height nothing blocks it (a shelf across the room at 1.5 m).
  Model shelf("shelf");
  shelf.box(Material{"m", {1, 1, 1}, ""}, Box3{-2, 1.5, -0.1, 2, 1.6, 0.1});
  EXPECT_TRUE(room.place_at({Member{std::make_shared<const Model>(std::move(shelf))}}, 0.0, 1.0, 0));
}

}  // namespace
}  // namespace hernav::scenegen
