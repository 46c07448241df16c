// Evaluation episodes as data: the draw's distances and bins, the file's round trip, and the
// refusals that keep a file from being played on other rooms or under other rules.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/task/episode_draw.hpp"
#include "hernav/task/episode_file.hpp"
#include "hernav/task/shortest_path.hpp"
#include "../support/error_message.hpp"
#include "../sim/sim_test_support.hpp"

namespace hernav {
namespace {

task::EpisodeDrawConfig small_room_draw() {
  task::EpisodeDrawConfig d;
  d.per_room = 12;
  d.bin_edges_m = {0.5, 1.0, 1.5};  // the small room is 2.4 m a side
  d.seed = 3;
  return d;
}

TEST(EpisodeDraw, EveryEpisodeIsFarEnoughAlongTheFloorAndTheBinsAreFilledInTurn) {
  const task::NavTask task(test::small_room_config(), task::TaskConfig{});
  const auto draw = small_room_draw();
  const auto episodes = task::draw_episode_set(task, draw);
  ASSERT_EQ(episodes.size(), 12u);
  const sim::NavGrid& grid = *task.sim().world(0).grid;
  std::vector<int> per_bin(3, 0);
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const auto& e = episodes[i];
    const int start = sim::NavGrid::pose_cell(e.start_pose);
    EXPECT_GE(e.geodesic_m, 0.5);
    EXPECT_GE(e.geodesic_m + 1e-9, e.euclidean_m);  // the floor's way is never shorter than the line
    EXPECT_LE(e.shortest_path_m, e.geodesic_m);     // within the radius comes no later than the point
    EXPECT_GT(e.euclidean_m, task.rules().success_distance());
    EXPECT_DOUBLE_EQ(e.geodesic_m, task::geodesic_distance_m(grid, start, e.goal_cell));
    EXPECT_EQ(task::distance_bin(draw.bin_edges_m, e.geodesic_m), static_cast<int>(i % 3)) << i;
    ++per_bin[static_cast<std::size_t>(task::distance_bin(draw.bin_edges_m, e.geodesic_m))];
  }
  EXPECT_EQ(per_bin, (std::vector<int>{4, 4, 4}));
  // The same seed draws the same episodes; another seed others.
  const auto again = task::draw_episode_set(task, draw);
  auto other_seed = draw;
  other_seed.seed = 4;
  const auto other = task::draw_episode_set(task, other_seed);
  int same = 0;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    EXPECT_EQ(again[i].start_pose, episodes[i].start_pose);
    EXPECT_EQ(again[i].goal_cell, episodes[i].goal_cell);
    same += other[i].start_pose == episodes[i].start_pose && other[i].goal_cell == episodes[i].goal_cell;
  }
  EXPECT_LT(same, 3);
}

TEST(EpisodeDraw, ARoomsEpisodesDoNotDependOnTheOtherRooms) {
  auto two = test::small_room_config();
  two.scenes.push_back({test::default_scene().string()});
  const task::NavTask one_room(test::small_room_config(), task::TaskConfig{}), two_rooms(two, task::TaskConfig{});
  const auto a = task::draw_episode_set(one_room, small_room_draw());
  const auto b = task::draw_episode_set(two_rooms, small_room_draw());
  ASSERT_EQ(b.size(), 24u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i].scene, 0);
    EXPECT_EQ(b[i].start_pose, a[i].start_pose);
    EXPECT_EQ(b[i].goal_cell, a[i].goal_cell);
    EXPECT_EQ(b[i + 12].scene, 1);
  }
}

TEST(EpisodeDraw, ARoomWithoutSuchDistancesIsNamed) {
  const task::NavTask task(test::small_room_config(), task::TaskConfig{});
  auto far = small_room_draw();
  far.bin_edges_m = {30.0};
  EXPECT_NE(test::error_message([&] { task::draw_episode_set(task, far); }).find("small_room"), std::string::npos);
  far.bin_edges_m = {1.0, 0.5};
  EXPECT_NE(test::error_message([&] { task::draw_episode_set(task, far); }).find("increasing"), std::string::npos);
}

TEST(EpisodeFile, RoundTripsAndPlaysTheSameEpisodes) {
  test::ScratchDir dir("episode_file");
  const task::NavTask task(test::small_room_config(), task::TaskConfig{});
  const auto draw = small_room_draw();
  const auto episodes = task::draw_episode_set(task, draw);
  const auto file = dir.path() / "episodes.json";
  task::write_episode_file(file, task, episodes, draw);

  const task::EpisodeFile read = task::read_episode_file(file);
  ASSERT_EQ(read.scenes.size(), 1u);
  EXPECT_TRUE(std::filesystem::equivalent(read.scenes[0], test::small_room()));
  EXPECT_EQ(read.crc32, task::crc32_hex(file));
  EXPECT_EQ(read.crc32.size(), 8u);
  const auto played = task::episodes_on(task, read);
  ASSERT_EQ(played.size(), episodes.size());
  for (std::size_t i = 0; i < played.size(); ++i) {
    EXPECT_EQ(played[i].start_pose, episodes[i].start_pose);
    EXPECT_EQ(played[i].goal_cell, episodes[i].goal_cell);
    EXPECT_EQ(played[i].previous_action, episodes[i].previous_action);
    EXPECT_DOUBLE_EQ(played[i].geodesic_m, episodes[i].geodesic_m);
    EXPECT_DOUBLE_EQ(played[i].shortest_path_m, episodes[i].shortest_path_m);
  }
  // Habitat's fields, and a shortest path that walks from the start to the goal a cell at a time.
  const YAML::Node root = YAML::LoadFile(file.string());
  const YAML::Node first = root["episodes"][0];
  EXPECT_EQ(first["episode_id"].as<std::string>(), "0");
  EXPECT_EQ(first["start_rotation"].size(), 4u);
  EXPECT_DOUBLE_EQ(first["goals"][0]["radius"].as<double>(), task.rules().success_distance());
  const sim::NavGrid& grid = *task.sim().world(0).grid;
  const YAML::Node path = first["shortest_path_cells"];
  EXPECT_EQ(path[0].as<int>(), sim::NavGrid::pose_cell(episodes[0].start_pose));
  EXPECT_EQ(path[path.size() - 1].as<int>(), episodes[0].goal_cell);
  EXPECT_NEAR(double(path.size() - 1) * grid.grid_size(), episodes[0].geodesic_m, 1e-9);
  for (std::size_t k = 1; k < path.size(); ++k)
    EXPECT_NEAR((grid.position(path[k].as<int>()) - grid.position(path[k - 1].as<int>())).norm(), grid.grid_size(), 1e-9);
  // The summary: 4 episodes per bin, and the share of detours counted from the episodes.
  int detours = 0;
  for (const auto& e : episodes) detours += e.geodesic_m >= task::kDetourRatio * e.euclidean_m;
  EXPECT_EQ(root["summary"]["bins"][1]["episodes"].as<int>(), 4);
  EXPECT_NEAR(root["summary"]["detour_share"].as<double>(), detours / 12.0, 1e-6);
}

TEST(EpisodeFile, RefusesAChangedRoomOtherRulesAndMalformedFiles) {
  test::ScratchDir dir("episode_file_refusals");
  // A copy of the small room, so that it can be changed after the draw.
  const auto room = dir.path() / "room";
  std::filesystem::copy(test::small_room().parent_path(), room, std::filesystem::copy_options::recursive);
  auto sim = test::small_room_config();
  sim.scenes = {config::Path{(room / "scene.yaml").string()}};
  const task::NavTask task(sim, task::TaskConfig{});
  const auto draw = small_room_draw();
  const auto file = dir.path() / "episodes.json";
  task::write_episode_file(file, task, task::draw_episode_set(task, draw), draw);
  const task::EpisodeFile read = task::read_episode_file(file);

  task::TaskConfig wider;
  wider.success_distance = 0.5;
  const task::NavTask other_rules(sim, wider);
  EXPECT_NE(test::error_message([&] { task::episodes_on(other_rules, read); }).find("task.success_distance 0.36"), std::string::npos);
  auto coarse = sim;
  coarse.grid_size = 0.25;
  const task::NavTask other_grid(coarse, task::TaskConfig{});
  EXPECT_NE(test::error_message([&] { task::episodes_on(other_grid, read); }).find("sim.grid_size"), std::string::npos);

  std::ofstream(room / "scene.yaml", std::ios::app) << "# edited\n";
  const task::NavTask edited(sim, task::TaskConfig{});
  EXPECT_NE(test::error_message([&] { task::episodes_on(edited, read); }).find("changed since its episodes were drawn"),
            std::string::npos);

  const auto bad = dir.write("bad.json", "{\"format\": \"something-else\"}");
  EXPECT_NE(test::error_message([&] { task::read_episode_file(bad); }).find("not an episodes file"), std::string::npos);
  std::string text = read_file(file);
  text.replace(text.find("\"start_pose\""), 12, "\"begin_pose\"");
  const auto missing = dir.write("missing.json", text);
  EXPECT_NE(test::error_message([&] { task::read_episode_file(missing); }).find("episode 0 has no 'start_pose'"), std::string::npos);
}

}  // namespace
}  // namespace hernav
