// The experiment's report folder: results.json (every metric per seed, mean and spread, the
// revision and command line), report.md (our tables beside the thesis's, with figures) and the
// figures it shows. Written from the runs' result.json files, so it can be rebuilt at any time.
#pragma once
#include <filesystem>
#include <vector>

#include "hernav/exp/experiment.hpp"

namespace hernav::exp {

std::filesystem::path write_report(const ExperimentConfig& experiment, const std::vector<PlannedRun>& runs,
                                   const std::filesystem::path& root, const ExperimentOptions& options);

}  // namespace hernav::exp
