// The generated rooms that configurations with `train_scenes: generated` train on (the
// experiment's generated_rooms): made once under <root>/shared/rooms/, in an order where the first
// N rooms are the same for every N, so the scaling curve's agents train on nested sets.
#pragma once
#include <filesystem>
#include <vector>

#include "hernav/exp/experiment_config.hpp"

namespace hernav::exp {

std::filesystem::path training_rooms_dir(const std::filesystem::path& root);

// Makes rooms 1 .. count unless rooms.txt lists at least that many made with the same seed and
// categories. Called under the experiment's shared-stage lock, so shards never make them twice.
void prepare_training_rooms(const GeneratedRoomsConfig& rooms, const std::filesystem::path& root, int count);

// The scene.yaml files of the first `count` rooms; an Error when fewer were made.
std::vector<std::filesystem::path> training_rooms(const std::filesystem::path& root, int count);

}  // namespace hernav::exp
