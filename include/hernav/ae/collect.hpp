// `hernav collect`: random-policy episodes of the task (`rules`: when an episode ends and the
// next begins) through the dataset's scenes, split by scene into train and test, written as two
// frame files and a manifest.
#pragma once
#include <filesystem>

#include "hernav/ae/dataset_config.hpp"
#include "hernav/sim/sim_config.hpp"
#include "hernav/task/task_config.hpp"

namespace hernav::ae {

struct CollectSummary {
  std::filesystem::path dir;
  std::size_t train_frames = 0;
  std::size_t test_frames = 0;
  std::size_t train_scenes = 0;
  std::size_t test_scenes = 0;
};

// The dataset folder a config names (dataset.path, else <run_dir>/dataset).
std::filesystem::path dataset_dir(const DatasetConfig& dataset, const std::filesystem::path& run_dir);

// Collects the dataset. Deterministic for a seed. Refuses to replace an existing dataset unless
// dataset.overwrite; writes into a temporary folder and renames it, so a crash leaves no half dataset.
CollectSummary collect(const DatasetConfig& dataset, const sim::SimConfig& sim, const task::TaskConfig& rules,
                       const std::filesystem::path& run_dir, std::uint64_t seed);

}  // namespace hernav::ae
