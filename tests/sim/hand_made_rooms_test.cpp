// The sealed hand-made test rooms of experiments/generalisation/rooms load with the default agent
// (0.18 m grid, radius 0.15 m, 1 m tall), from a free start, with the reachable floor their README
// records. The miniworld rooms need the Python package miniworld (pip install miniworld; `make
// test` installs it): without it they fail with the loader's one-line error, which says so.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <set>
#include <sstream>

#include "hernav/core/error.hpp"
#include "hernav/sim/scene_world.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

struct HandMadeRoom {
  const char* name;
  const char* category;
  int reachable_cells;  // as recorded in the rooms' README.md
  bool miniworld;       // built from the miniworld package's files
};

const HandMadeRoom kHandMadeRooms[] = {
    {"kitchen_galley", "kitchen", 311, false},       {"kitchen_island", "kitchen", 544, false},
    {"living_lshape", "living_room", 722, false},    {"living_divided", "living_room", 312, false},
    {"bedroom_small", "bedroom", 116, false},        {"bedroom_master", "bedroom", 395, false},
    {"bathroom_family", "bathroom", 185, false},     {"washroom_miniworld", "bathroom", 416, true},
    {"office_miniworld", "other", 517, true},
};

// GoogleTest names a failing case's parameter with this rather than its bytes.
void PrintTo(const HandMadeRoom& room, std::ostream* out) { *out << room.name; }

std::filesystem::path hand_made_rooms_dir() {
  return std::filesystem::path(HERNAV_SOURCE_DIR) / "experiments" / "generalisation" / "rooms";
}

std::string hand_made_scene_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class HandMadeRooms : public ::testing::TestWithParam<HandMadeRoom> {};

TEST_P(HandMadeRooms, LoadsWithTheReachableFloorItsReadmeRecords) {
  const HandMadeRoom& room = GetParam();
  const auto scene_yaml = hand_made_rooms_dir() / room.name / "scene.yaml";
  std::shared_ptr<const sim::SceneWorld> world;
  try {
    world = sim::load_scene_world(scene_yaml, sim::SimConfig{});
  } catch (const Error& e) {
    FAIL() << e.what();
  }
  EXPECT_EQ(world->scene.name, room.name);
  EXPECT_EQ(world->scene.category, room.category);
  // Within 5 % of the recorded count: a sealed room that changes shape fails here.
  const int cells = world->grid->cell_count();
  EXPECT_NEAR(cells, room.reachable_cells, room.reachable_cells / 20) << room.name;
  // At most every grid point of the floor: a room whose walls leak would flood past this.
  const Eigen::Vector4d& b = world->scene.bounds;
  const double grid = world->grid->grid_size();
  EXPECT_LT(cells, ((b[2] - b[0]) / grid + 1) * ((b[3] - b[1]) / grid + 1)) << room.name;
  EXPECT_GE(cells, 100) << room.name << ": too small a floor for episodes of 3 m and more";
  EXPECT_GT(world->scene.textures.size(), 0u) << room.name;
}

TEST_P(HandMadeRooms, MiniworldRoomsTakeTheirFilesFromThePackage) {
  const HandMadeRoom& room = GetParam();
  const std::string text = hand_made_scene_text(hand_made_rooms_dir() / room.name / "scene.yaml");
  EXPECT_EQ(text.find("package:miniworld/") != std::string::npos, room.miniworld) << room.name;
}

INSTANTIATE_TEST_SUITE_P(Sealed, HandMadeRooms, ::testing::ValuesIn(kHandMadeRooms),
                         [](const ::testing::TestParamInfo<HandMadeRoom>& p) { return std::string(p.param.name); });

TEST(HandMadeRoomSet, EveryRoomFolderIsTestedAndEveryCategoryIsThere) {
  std::set<std::string> listed, categories;
  int miniworld = 0;
  for (const auto& room : kHandMadeRooms) {
    listed.insert(room.name);
    categories.insert(room.category);
    miniworld += room.miniworld;
  }
  std::set<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(hand_made_rooms_dir()))
    if (std::filesystem::is_regular_file(entry.path() / "scene.yaml")) found.insert(entry.path().filename().string());
  EXPECT_EQ(found, listed);
  EXPECT_GE(listed.size(), 8u);
  for (const char* category : {"kitchen", "living_room", "bedroom", "bathroom"})
    EXPECT_TRUE(categories.count(category)) << category;
  EXPECT_GE(miniworld, 2);
}

}  // namespace
}  // namespace hernav
