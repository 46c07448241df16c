// A set of evaluation episodes as a file, so that every agent is measured on the same episodes
// and two agents can be compared episode by episode. JSON with the fields of Habitat's PointNav
// episodes (episode_id, scene_id, start_position, start_rotation, goals[].position and radius,
// info.geodesic_distance and euclidean_distance) plus hernav's own: the grid's start pose, goal
// cell and previous action (what the episode is run from), the shortest path's cells, and a
// CRC-32 per room so that a room changed since the draw is refused. docs/task.md describes it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hernav/task/episode.hpp"
#include "hernav/task/episode_draw.hpp"
#include "hernav/task/nav_task.hpp"

namespace hernav::task {

struct EpisodeFile {
  std::vector<std::filesystem::path> scenes;  // absolute; EpisodeSpec::scene indexes them
  std::vector<std::uint32_t> scene_crc32;      // of each scene.yaml when drawn
  std::vector<EpisodeSpec> episodes;           // as written (distances from the file)
  // The task they were drawn for: a task with other rules would answer another question.
  double success_distance = 0, grid_size = 0;
  int max_steps = 0;
  std::string crc32;  // of the file's bytes, 8 hex digits
};

// Writes `episodes` of `task`'s rooms (scene paths relative to the file's folder) with the draw's
// settings and a summary: episodes per bin and the share that needs a detour (kDetourRatio).
void write_episode_file(const std::filesystem::path& file, const NavTask& task, const std::vector<EpisodeSpec>& episodes,
                        const EpisodeDrawConfig& drawn_with);

// Reads a file write_episode_file wrote; any missing or malformed field is an Error naming the
// file and the episode.
EpisodeFile read_episode_file(const std::filesystem::path& file);

// The file's episodes on `task`, which must hold the file's scenes in the file's order and the
// file's success distance, time-out and grid size: each is rebuilt from its start pose, goal cell
// and previous action, and must find the file's goal position and geodesic distance again (an
// Error names the episode when the room or the grid changed), and each scene.yaml its CRC-32.
std::vector<EpisodeSpec> episodes_on(const NavTask& task, const EpisodeFile& file);

// The CRC-32 of a file's bytes as 8 hex digits.
std::string crc32_hex(const std::filesystem::path& file);

}  // namespace hernav::task
