// The run folder that all stages of one pipeline share (collect, train-ae, train, eval).
#pragma once
#include <filesystem>

#include "hernav/pipeline/config.hpp"

namespace hernav::pipeline {

// The run folder a config names, absolute (run_dir is relative to the current folder).
std::filesystem::path run_folder(const Config& config);

// Resolves config.precision for this CPU (an Error where it cannot run bf16), creates
// config.run_dir if needed and writes config.resolved.yaml into it (atomically), so a run can
// always be reproduced from its folder and says what it ran. Returns the folder.
std::filesystem::path prepare_run_dir(Config& config);

}  // namespace hernav::pipeline
