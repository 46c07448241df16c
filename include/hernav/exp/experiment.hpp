// `hernav experiment`: runs every configuration of an experiment file under each of its rules for
// each seed, on one shared dataset and autoencoder, then writes the report. Each run lives in its
// own folder and is skipped once its result.json exists; an interrupted run resumes from its
// checkpoint, so calling the command again continues where it stopped.
//
//   <run_dir>/shared/                       dataset and autoencoder (collect + train-ae)
//   <run_dir>/runs/<name>/<rules>/seed-<s>/  one training run, its evaluations and result.json
//   <run_dir>/report/                        results.json, report.md, figures
//   <run_dir>/shards.json                    the shard count, file digest and revision, once sharded
//
// `--shard I/N` runs the I-th of N disjoint parts of the runs, so N machines (a Slurm job array,
// mpirun ranks) share one experiment folder; the call that finishes the last run writes the
// merged report (docs/experiments.md).
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hernav/pipeline/config.hpp"
#include "hernav/exp/experiment_config.hpp"

namespace hernav::exp {

struct PlannedRun {
  std::size_t entry = 0;  // index into ExperimentConfig::configs
  std::string rules;      // thesis | hernav
  int seed = 1;
  std::filesystem::path folder;
};

// The I-th of N parts of an experiment's runs (1 <= index <= count); count 0: all of them.
struct Shard {
  int index = 0;
  int count = 0;

  bool active() const { return count > 0; }
  std::string str() const;  // "2/4"
};

// "I/N" as given to --shard; an Error for anything else.
Shard parse_shard(const std::string& spec);

// <run_dir>/shards.json, written by an experiment's first shard: what every shard and every run
// merged into its report must share.
struct ShardPlan {
  int count = 0;
  std::string experiment_digest;
  std::string revision;
};
std::filesystem::path shard_plan_file(const std::filesystem::path& root);
// The folder's plan, or none when it was never sharded; an Error naming the file when damaged.
std::optional<ShardPlan> read_shard_plan(const std::filesystem::path& root);

struct ExperimentOptions {
  std::vector<std::string> only;  // run just these configurations (empty: all)
  bool report_only = false;       // write the report from the finished runs, run nothing
  bool shared_only = false;       // prepare the shared dataset and autoencoder, run nothing else
  bool open_test_set = false;     // let configurations evaluate the sealed test set (test-rooms)
  Shard shard;                    // run only this part of the runs (inactive: all)
  std::string command_line;       // recorded in results.json
  std::string revision;           // the source revision, recorded in results.json
};

struct ExperimentSummary {
  std::filesystem::path report_dir;
  int runs = 0;           // runs the experiment has
  int finished = 0;       // runs with a result
  int ran_now = 0;        // runs finished by this call
  double seconds = 0;     // this call
};

std::vector<PlannedRun> plan_runs(const ExperimentConfig& experiment, const std::filesystem::path& root);

// The order runs are run in: seed 1 of every configuration first, so an experiment cut short still
// covers every row. Indices into plan_runs(); shard I of N takes the positions p with p % N == I - 1.
std::vector<std::size_t> run_order(const std::vector<PlannedRun>& runs);
bool in_shard(std::size_t position, const Shard& shard);

// The config of one run (shared keys, then the rules' keys, then the configuration's own keys),
// with the run folder, seed, shared dataset and encoder filled in.
pipeline::Config run_config(const ExperimentConfig& experiment, const PlannedRun& run, const std::filesystem::path& root);

ExperimentSummary run_experiment(const ExperimentConfig& experiment, const ExperimentOptions& options);

// The run's result file (present once it has trained and been evaluated).
std::filesystem::path result_file(const PlannedRun& run);

}  // namespace hernav::exp
