#include "hernav/task/episode_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/json_writer.hpp"
#include "hernav/task/shortest_path.hpp"

namespace hernav::task {
namespace {

constexpr const char* kFormat = "hernav-episodes-1";

std::string hex(std::uint32_t v) {
  char text[9];
  std::snprintf(text, sizeof text, "%08x", v);
  return text;
}

std::uint32_t crc32_of_file(const std::filesystem::path& file) {
  const std::string bytes = read_file(file);
  return crc32_of(bytes.data(), bytes.size());
}

JsonArray point(const Eigen::Vector2d& xz) { return JsonArray().add(xz.x()).add(0.0).add(xz.y()); }

JsonObject episode_json(const NavTask& task, const EpisodeSpec& e, std::size_t id, const std::string& scene_id) {
  const sim::NavGrid& grid = *task.sim().world(e.scene).grid;
  const int start_cell = sim::NavGrid::pose_cell(e.start_pose);
  // Yaw about +y in (-180°, 180°]: hernav's camera looks along +z at heading 0 and turns by 90°
  // a heading.
  const int heading = sim::NavGrid::pose_heading(e.start_pose);
  const double yaw = (heading <= 2 ? heading : heading - sim::kHeadings) * std::numbers::pi / 2;
  JsonArray path;
  for (const int c : shortest_path(grid, start_cell, [&](int cell) { return cell == e.goal_cell; })) path.add(c);
  return JsonObject()
      .add("episode_id", std::to_string(id))
      .add("scene_id", scene_id)
      .add("start_position", point(grid.position(start_cell)))
      .add("start_rotation", JsonArray().add(0.0).add(std::sin(yaw / 2)).add(0.0).add(std::cos(yaw / 2)))
      .add("goals", JsonArray().add(JsonObject().add("position", point(e.goal)).add("radius", task.rules().success_distance())))
      .add("info", JsonObject()
                       .add("geodesic_distance", e.geodesic_m)
                       .add("euclidean_distance", e.euclidean_m)
                       .add("shortest_path_to_radius", e.shortest_path_m))
      .add("shortest_path_cells", path)
      .add("hernav", JsonObject()
                         .add("scene", e.scene)
                         .add("start_pose", e.start_pose)
                         .add("goal_cell", e.goal_cell)
                         .add("previous_action", e.previous_action));
}

// The summary a reader sees first: episodes per room and per bin, and the detour share.
JsonObject summary_json(const std::vector<EpisodeSpec>& episodes, const EpisodeDrawConfig& config, int rooms) {
  const auto& edges = config.bin_edges_m;
  std::vector<int> per_bin(edges.size(), 0);
  int detours = 0;
  for (const auto& e : episodes) {
    const int b = distance_bin(edges, e.geodesic_m);
    if (b >= 0) ++per_bin[static_cast<std::size_t>(b)];
    detours += e.geodesic_m >= kDetourRatio * e.euclidean_m;
  }
  JsonArray bins;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    JsonObject bin;
    bin.add("from_m", edges[k]);
    if (k + 1 < edges.size()) bin.add("to_m", edges[k + 1]);
    else bin.add_null("to_m");
    bins.add(bin.add("episodes", per_bin[k]));
  }
  return JsonObject()
      .add("episodes", episodes.size())
      .add("rooms", rooms)
      .add("bins", bins)
      .add("detour_ratio", kDetourRatio)
      .add("detour_share", episodes.empty() ? 0.0 : double(detours) / double(episodes.size()));
}

// A field of episode `id`, or an Error naming the file and the episode.
YAML::Node field(const YAML::Node& node, const char* key, const std::filesystem::path& file, std::size_t id) {
  const YAML::Node value = node[key];
  if (!value) fail(file.string(), ": episode ", id, " has no '", key, "'");
  return value;
}

template <class T>
T as(const YAML::Node& node, const char* what, const std::filesystem::path& file, std::size_t id) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    fail(file.string(), ": episode ", id, ": '", what, "' is not a ", std::is_integral_v<T> ? "whole number" : "number");
  }
}

}  // namespace

std::string crc32_hex(const std::filesystem::path& file) { return hex(crc32_of_file(file)); }

void write_episode_file(const std::filesystem::path& file, const NavTask& task, const std::vector<EpisodeSpec>& episodes,
                        const EpisodeDrawConfig& drawn_with) {
  const std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
  std::vector<std::string> scene_ids;
  JsonArray scenes(JsonLayout{"\n    ", ",\n    ", "\n  "});
  for (const auto& world : task.sim().worlds()) {
    const std::filesystem::path scene = std::filesystem::absolute(world->scene.file).lexically_normal();
    scene_ids.push_back(scene.lexically_relative(folder).generic_string());
    scenes.add(JsonObject().add("scene_id", scene_ids.back()).add("crc32", hex(crc32_of_file(scene))));
  }
  JsonArray list(JsonLayout{"\n    ", ",\n    ", "\n  "});
  for (std::size_t i = 0; i < episodes.size(); ++i)
    list.add(episode_json(task, episodes[i], i, scene_ids.at(static_cast<std::size_t>(episodes[i].scene))));
  JsonArray edges;
  for (const double e : drawn_with.bin_edges_m) edges.add(e);
  const JsonObject draw = JsonObject()
                              .add("per_room", drawn_with.per_room)
                              .add("bin_edges_m", edges)
                              .add("seed", drawn_with.seed)
                              .add("goals", config::name_of(drawn_with.goals))
                              .add("success_distance", task.rules().success_distance())
                              .add("max_steps", task.config().max_steps)
                              .add("grid_size", task.sim().config().grid_size);
  const JsonObject root = JsonObject(JsonLayout{"\n  ", ",\n  ", "\n"})
                              .add("format", kFormat)
                              .add("drawn_with", draw)
                              .add("summary", summary_json(episodes, drawn_with, task.scene_count()))
                              .add("scenes", scenes)
                              .add("episodes", list);
  write_file_atomic(file, root.str() + "\n");
}

EpisodeFile read_episode_file(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());  // JSON is YAML
  } catch (const YAML::Exception& e) {
    fail(file.string(), ": not an episodes file (", e.msg, ")");
  }
  if (!root.IsMap() || !root["format"] || root["format"].as<std::string>("") != kFormat)
    fail(file.string(), ": not an episodes file (its \"format\" is not \"", kFormat, "\"; write one with `hernav episodes`)");
  EpisodeFile out;
  const std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
  if (!root["scenes"] || !root["scenes"].IsSequence() || root["scenes"].size() == 0)
    fail(file.string(), ": no \"scenes\"");
  for (const auto& s : root["scenes"]) {
    if (!s["scene_id"] || !s["crc32"]) fail(file.string(), ": a scene without \"scene_id\" or \"crc32\"");
    out.scenes.push_back((folder / s["scene_id"].as<std::string>()).lexically_normal());
    out.scene_crc32.push_back(static_cast<std::uint32_t>(std::stoul(s["crc32"].as<std::string>(), nullptr, 16)));
  }
  const YAML::Node drawn = root["drawn_with"];
  if (!drawn || !drawn["success_distance"] || !drawn["max_steps"] || !drawn["grid_size"])
    fail(file.string(), ": no \"drawn_with\" with success_distance, max_steps and grid_size");
  out.success_distance = drawn["success_distance"].as<double>();
  out.max_steps = drawn["max_steps"].as<int>();
  out.grid_size = drawn["grid_size"].as<double>();
  if (!root["episodes"] || !root["episodes"].IsSequence()) fail(file.string(), ": no \"episodes\" list");
  std::size_t id = 0;
  for (const auto& node : root["episodes"]) {
    const YAML::Node own = field(node, "hernav", file, id), info = field(node, "info", file, id);
    EpisodeSpec e;
    e.scene = as<int>(field(own, "scene", file, id), "hernav.scene", file, id);
    e.start_pose = as<int>(field(own, "start_pose", file, id), "hernav.start_pose", file, id);
    e.goal_cell = as<int>(field(own, "goal_cell", file, id), "hernav.goal_cell", file, id);
    e.previous_action = as<int>(field(own, "previous_action", file, id), "hernav.previous_action", file, id);
    const YAML::Node goal = field(node, "goals", file, id)[0]["position"];
    if (!goal || !goal.IsSequence() || goal.size() != 3) fail(file.string(), ": episode ", id, ": no goals[0].position");
    e.goal = {as<double>(goal[0], "goals[0].position", file, id), as<double>(goal[2], "goals[0].position", file, id)};
    e.geodesic_m = as<double>(field(info, "geodesic_distance", file, id), "info.geodesic_distance", file, id);
    e.euclidean_m = as<double>(field(info, "euclidean_distance", file, id), "info.euclidean_distance", file, id);
    e.shortest_path_m = as<double>(field(info, "shortest_path_to_radius", file, id), "info.shortest_path_to_radius", file, id);
    if (e.scene < 0 || e.scene >= static_cast<int>(out.scenes.size()))
      fail(file.string(), ": episode ", id, ": hernav.scene ", e.scene, " is not one of its ", out.scenes.size(), " scenes");
    out.episodes.push_back(e);
    ++id;
  }
  out.crc32 = crc32_hex(file);
  return out;
}

std::vector<EpisodeSpec> episodes_on(const NavTask& task, const EpisodeFile& file) {
  if (task.scene_count() != static_cast<int>(file.scenes.size()))
    fail("episodes: the task has ", task.scene_count(), " scenes, the file ", file.scenes.size());
  const auto differs = [](double a, double b) { return std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(b)); };
  if (differs(task.rules().success_distance(), file.success_distance) || task.config().max_steps != file.max_steps ||
      differs(task.sim().config().grid_size, file.grid_size))
    fail("episodes: drawn for task.success_distance ", file.success_distance, ", task.max_steps ", file.max_steps,
         " and sim.grid_size ", file.grid_size, "; this run has ", task.rules().success_distance(), ", ",
         task.config().max_steps, " and ", task.sim().config().grid_size, " (set them, or draw episodes for it)");
  for (std::size_t s = 0; s < file.scenes.size(); ++s) {
    const auto& scene = task.sim().world(static_cast<int>(s)).scene.file;
    if (crc32_of_file(scene) != file.scene_crc32[s])
      fail(scene.string(), ": changed since its episodes were drawn (CRC-32 ", crc32_hex(scene), ", the file says ",
           hex(file.scene_crc32[s]), ")");
  }
  std::vector<EpisodeSpec> out;
  for (std::size_t id = 0; id < file.episodes.size(); ++id) {
    const EpisodeSpec& f = file.episodes[id];
    const EpisodeSpec e = task.episode(f.scene, f.start_pose, f.goal_cell, f.previous_action);
    // The file's figures are "%.6g": agreement to a micrometre says the same room and grid.
    if ((e.goal - f.goal).norm() > 1e-4 || !(std::abs(e.geodesic_m - f.geodesic_m) < 1e-4))
      fail("episodes: episode ", id, " in ", task.sim().world(f.scene).scene.file.string(), ": goal cell ", f.goal_cell,
           " is at (", e.goal.x(), ", ", e.goal.y(), ") ", e.geodesic_m, " m away along the floor; the file says (",
           f.goal.x(), ", ", f.goal.y(), ") ", f.geodesic_m, " m (another sim.grid_size, or a changed room?)");
    out.push_back(e);
  }
  return out;
}

}  // namespace hernav::task
