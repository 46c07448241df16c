// The run folder that all stages of one pipeline share (collect, train-ae, train, eval).
#pragma once
#include <filesystem>
#include <optional>
#include <string_view>

#include "hernav/core/folder_lock.hpp"
#include "hernav/pipeline/config.hpp"

namespace hernav::pipeline {

// The run folder a config names, absolute (run_dir is relative to the current folder).
std::filesystem::path run_folder(const Config& config);

// A run folder made ready for one stage: where it is, and the stage's lock on it, held while the
// PreparedRun lives (none on MPI ranks other than 0, which write nothing there).
struct PreparedRun {
  std::filesystem::path dir;
  std::optional<FolderLock> lock;
};

// Resolves config.precision for this CPU (an Error where it cannot run bf16), creates
// config.run_dir if needed, locks it for `command` (an Error naming the holder if another
// command writes there) and writes config.resolved.yaml into it (atomically), so a run can
// always be reproduced from its folder and says what it ran.
PreparedRun prepare_run_dir(Config& config, std::string_view command);

}  // namespace hernav::pipeline
