// One row per evaluation episode (episodes.csv beside eval.json): which episode it was and how
// it ended under both collision rules, so that reports, intervals and paired comparisons are
// computed from the episodes themselves.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "hernav/task/episode.hpp"

namespace hernav::task {

// An episode's outcome as one word: success, collision or timeout.
const char* outcome_name(const EpisodeRecord& r);

// The table's text: a header line, then a row per episode. thesis[i] and collisions_not_fatal[i]
// are episode i under the two rules; rooms[scene] names the scene.yaml of EpisodeSpec::scene;
// grid_size turns metres moved into cells.
std::string episode_table_csv(const std::vector<EpisodeRecord>& thesis, const std::vector<EpisodeRecord>& collisions_not_fatal,
                              const std::vector<std::filesystem::path>& rooms, double grid_size);

}  // namespace hernav::task
