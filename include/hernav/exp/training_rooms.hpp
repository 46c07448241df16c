// Generated rooms of an experiment, made once under <root>/shared/: the agents' training rooms
// (`train_scenes: generated`, the experiment's generated_rooms) in shared/rooms/, and the room
// sets no agent trains on (room_sets: validation, test) in shared/rooms-<set>/. Each is made in
// an order where the first N rooms are the same for every N, so the scaling curve's agents train
// on nested sets.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "hernav/exp/experiment_config.hpp"

namespace hernav::exp {

std::filesystem::path training_rooms_dir(const std::filesystem::path& root);
std::filesystem::path room_set_dir(const std::filesystem::path& root, const std::string& set);

// Makes rooms 1 .. count of `rooms` (its seed and categories) in `dir` unless dir/rooms.txt lists
// at least that many made with the same seed and categories. Called under the experiment's
// shared-stage lock, so shards never make them twice.
void prepare_rooms(const GeneratedRoomsConfig& rooms, const std::filesystem::path& dir, int count, const char* what);
void prepare_training_rooms(const GeneratedRoomsConfig& rooms, const std::filesystem::path& root, int count);

// The scene.yaml files of the first `count` rooms of `dir`; an Error when fewer were made.
std::vector<std::filesystem::path> listed_rooms(const std::filesystem::path& dir, int count);
std::vector<std::filesystem::path> training_rooms(const std::filesystem::path& root, int count);

}  // namespace hernav::exp
