// The hand-made rooms of experiments/generalisation: rooms/ (the first test's, opened, now
// development rooms), rooms-second/ (the second test's, opened once) and rooms-third/ (a third
// test's, sealed) load with the default agent (0.18 m grid, radius 0.15 m, 1 m tall), from a free
// start, with the reachable floor their set's README records. The miniworld rooms need the Python
// package miniworld (pip install miniworld; `make test` installs it): without it they fail with the
// loader's one-line error, which says so.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <ostream>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "hernav/core/error.hpp"
#include "hernav/sim/scene_world.hpp"
#include "sim_test_support.hpp"

namespace hernav {
namespace {

struct HandMadeRoom {
  const char* name;
  const char* category;
  int reachable_cells;  // as recorded in its set's README.md
  bool miniworld;       // built from the miniworld package's files
};

// experiments/generalisation/rooms
const HandMadeRoom kHandMadeRooms[] = {
    {"kitchen_galley", "kitchen", 311, false},       {"kitchen_island", "kitchen", 544, false},
    {"living_lshape", "living_room", 722, false},    {"living_divided", "living_room", 312, false},
    {"bedroom_small", "bedroom", 116, false},        {"bedroom_master", "bedroom", 395, false},
    {"bathroom_family", "bathroom", 185, false},     {"washroom_miniworld", "bathroom", 416, true},
    {"office_miniworld", "other", 517, true},
};

// experiments/generalisation/rooms-second
const HandMadeRoom kSecondHandMadeRooms[] = {
    {"kitchen_ushape", "kitchen", 256, false},       {"kitchen_diner", "kitchen", 306, false},
    {"living_open", "living_room", 654, false},      {"living_reading", "living_room", 166, false},
    {"bedroom_twin", "bedroom", 158, false},         {"bedroom_loft", "bedroom", 188, false},
    {"bathroom_ensuite", "bathroom", 177, false},    {"bathroom_narrow", "bathroom", 236, false},
    {"lobby_miniworld", "other", 708, true},         {"classroom_miniworld", "other", 282, true},
};

// experiments/generalisation/rooms-third
const HandMadeRoom kThirdHandMadeRooms[] = {
    {"kitchen_cottage", "kitchen", 213, false},      {"kitchen_nook", "kitchen", 304, false},
    {"living_bay", "living_room", 434, false},       {"living_snug", "living_room", 176, false},
    {"bedroom_bunk", "bedroom", 138, false},         {"bedroom_dressing", "bedroom", 259, false},
    {"bathroom_wetroom", "bathroom", 146, false},    {"bathroom_rolltop", "bathroom", 170, false},
    {"garage_miniworld", "other", 468, true},        {"gallery_miniworld", "other", 688, true},
};

// Each set: its folder under experiments/generalisation and its rooms.
struct HandMadeRoomSet {
  const char* dir;
  std::span<const HandMadeRoom> rooms;
};

const HandMadeRoomSet kHandMadeRoomSets[] = {
    {"rooms", kHandMadeRooms}, {"rooms-second", kSecondHandMadeRooms}, {"rooms-third", kThirdHandMadeRooms}};
// One INSTANTIATE_TEST_SUITE_P below for each set: a set added here needs its own.
static_assert(std::size(kHandMadeRoomSets) == 3, "instantiate the new set's cases below");

std::filesystem::path hand_made_rooms_dir(const char* set_dir) {
  return std::filesystem::path(HERNAV_SOURCE_DIR) / "experiments" / "generalisation" / set_dir;
}

// One test case: a room and the folder of its set.
struct HandMadeRoomCase {
  const char* set_dir;
  HandMadeRoom room;
  std::filesystem::path scene_yaml() const { return hand_made_rooms_dir(set_dir) / room.name / "scene.yaml"; }
};

std::vector<HandMadeRoomCase> hand_made_room_cases(const HandMadeRoomSet& set) {
  std::vector<HandMadeRoomCase> cases;
  for (const HandMadeRoom& room : set.rooms) cases.push_back({set.dir, room});
  return cases;
}

// GoogleTest names a failing case's parameter with this rather than its bytes.
void PrintTo(const HandMadeRoomCase& c, std::ostream* out) { *out << c.set_dir << "/" << c.room.name; }

std::string hand_made_room_case_name(const ::testing::TestParamInfo<HandMadeRoomCase>& p) {
  return std::string(p.param.room.name);
}

std::string hand_made_scene_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class HandMadeRooms : public ::testing::TestWithParam<HandMadeRoomCase> {};

TEST_P(HandMadeRooms, LoadsWithTheReachableFloorItsReadmeRecords) {
  const HandMadeRoom& room = GetParam().room;
  std::shared_ptr<const sim::SceneWorld> world;
  try {
    world = sim::load_scene_world(GetParam().scene_yaml(), sim::SimConfig{});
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
  const HandMadeRoom& room = GetParam().room;
  const std::string text = hand_made_scene_text(GetParam().scene_yaml());
  EXPECT_EQ(text.find("package:miniworld/") != std::string::npos, room.miniworld) << room.name;
}

INSTANTIATE_TEST_SUITE_P(FirstSet, HandMadeRooms, ::testing::ValuesIn(hand_made_room_cases(kHandMadeRoomSets[0])),
                         hand_made_room_case_name);
INSTANTIATE_TEST_SUITE_P(SecondSet, HandMadeRooms,
                         ::testing::ValuesIn(hand_made_room_cases(kHandMadeRoomSets[1])), hand_made_room_case_name);
INSTANTIATE_TEST_SUITE_P(ThirdSet, HandMadeRooms,
                         ::testing::ValuesIn(hand_made_room_cases(kHandMadeRoomSets[2])), hand_made_room_case_name);

TEST(HandMadeRoomSet, EveryRoomFolderIsTestedAndEveryCategoryIsThere) {
  std::set<std::string> all_names;
  size_t all_rooms = 0;
  for (const HandMadeRoomSet& set : kHandMadeRoomSets) {
    std::set<std::string> listed, categories;
    int miniworld = 0;
    for (const auto& room : set.rooms) {
      listed.insert(room.name);
      categories.insert(room.category);
      miniworld += room.miniworld;
    }
    std::set<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(hand_made_rooms_dir(set.dir)))
      if (std::filesystem::is_regular_file(entry.path() / "scene.yaml")) found.insert(entry.path().filename().string());
    EXPECT_EQ(found, listed) << set.dir;
    EXPECT_GE(listed.size(), 8u) << set.dir;
    for (const char* category : {"kitchen", "living_room", "bedroom", "bathroom"})
      EXPECT_TRUE(categories.count(category)) << set.dir << ": " << category;
    EXPECT_GE(miniworld, 2) << set.dir;
    all_names.insert(listed.begin(), listed.end());
    all_rooms += set.rooms.size();
  }
  EXPECT_EQ(all_names.size(), all_rooms) << "the sets share a room name";
}

// A folder of experiments/generalisation that holds a room (a folder with a scene.yaml) is a set
// listed above, so a new set's folder cannot go untested.
TEST(HandMadeRoomSet, EveryFolderOfRoomsIsAListedSet) {
  std::set<std::string> listed, found;
  for (const HandMadeRoomSet& set : kHandMadeRoomSets) listed.insert(set.dir);
  const auto root = std::filesystem::path(HERNAV_SOURCE_DIR) / "experiments" / "generalisation";
  for (const auto& dir : std::filesystem::directory_iterator(root)) {
    if (!dir.is_directory()) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
      if (std::filesystem::is_regular_file(entry.path() / "scene.yaml")) {
        found.insert(dir.path().filename().string());
        break;
      }
  }
  EXPECT_EQ(found, listed);
}

}  // namespace
}  // namespace hernav
