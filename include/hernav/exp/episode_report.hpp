// The report's tables for the sets played from episodes files (validation-rooms, test-rooms,
// bundled-rooms): per configuration and rules, each rate over rooms and seeds with its two-level
// bootstrap interval (core/bootstrap.hpp), from the runs' episodes.csv; and each configuration's
// paired difference in success to the set's first configuration, on the same episodes.
#pragma once
#include <string>
#include <vector>

#include "hernav/core/json_writer.hpp"
#include "hernav/exp/experiment.hpp"
#include "hernav/exp/experiment_config.hpp"

namespace hernav::exp {

struct EpisodeSetReport {
  std::string markdown;  // a section per set, empty when no configuration evaluates one
  JsonArray cells;       // an object per (set, configuration, rules) with a finished run
};

EpisodeSetReport episode_set_report(const ExperimentConfig& experiment, const std::vector<PlannedRun>& runs);

}  // namespace hernav::exp
