// What a stage that starts from scratch does with the run folder's previous files
// (docs/reliability.md): it moves them aside, its own outputs and every later stage's (which were
// made from them), into <run>/previous-<time>/, before it writes anything, so a folder never
// mixes two runs. Only files stages write are moved: the dataset, the resolved config, the lock
// and anything of the user's stay.
#pragma once
#include <filesystem>

namespace hernav::pipeline {

enum class Stage { train_ae, train };

// What a stage does with the run folder before it starts, on rank 0 for every rank under MPI
// (the others wait, and must not look at the folder while rank 0 moves files): it removes the
// temporary files of atomic writes a kill cut short (none can be in progress: the stage holds
// the folder's lock), finishes any set-aside that a kill cut short, then, when the stage starts from scratch (`resume` off, or no
// `checkpoint` to resume from), sets the previous run's files aside. Returns whether it starts
// from scratch, the same on every rank.
bool settle_run_folder(const std::filesystem::path& run_dir, Stage stage, bool resume,
                       const std::filesystem::path& checkpoint);

// The parts of it, on this process alone. remove_stale_temporaries removes <name>.tmp<pid>
// files (but in previous-* folders); finish_cut_short finishes the set-asides a kill
// interrupted; set_aside_outputs moves the outputs of `stage` and of every later stage, logs
// where, and returns the folder they went to (empty when there was nothing to move).
void remove_stale_temporaries(const std::filesystem::path& run_dir);
void finish_cut_short(const std::filesystem::path& run_dir);
std::filesystem::path set_aside_outputs(const std::filesystem::path& run_dir, Stage stage);

}  // namespace hernav::pipeline
