// What a stage that starts from scratch does with the run folder's previous files
// (docs/reliability.md): it moves them aside, its own outputs and every later stage's (which were
// made from them), into <run>/previous-<time>/, before it writes anything, so a folder never
// mixes two runs. The dataset, the resolved config and the lock stay.
#pragma once
#include <filesystem>

namespace hernav::pipeline {

enum class Stage { train_ae, train };

// Moves the outputs of `stage` and of every later stage out of `run_dir` (rank 0 only under MPI;
// the other ranks wait for it) and logs where. First it finishes any earlier move that was cut
// short. Returns the folder they went to; empty when there was nothing to move.
std::filesystem::path set_aside_outputs(const std::filesystem::path& run_dir, Stage stage);

}  // namespace hernav::pipeline
