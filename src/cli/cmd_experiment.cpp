// `hernav experiment FILE [--only NAME] [--shard I/N] [--report-only] [--list]`: a set of
// configurations over seeds, resumable, with a report folder (results.json, report.md, figures).
// Under mpirun each rank runs one shard.
#include <iostream>
#include <optional>

#include "hernav/cli/cli.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/mpi.hpp"
#include "hernav/core/source_revision.hpp"
#include "hernav/core/stop_request.hpp"
#include "hernav/exp/experiment.hpp"

namespace hernav::cli {

void add_experiment_command(CLI::App& app) {
  struct Options {
    std::string file;
    std::vector<std::string> overrides;
    std::string run_dir;
    std::vector<std::string> only;
    std::string shard;
    bool report_only = false;
    bool shared_only = false;
    bool open_test_set = false;
    bool list = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "experiment", "run a set of configurations over seeds (resumable) and write a report (docs/experiments.md)");
  command->add_option("file", options->file, "experiment file, e.g. experiments/table-a4/config.yaml")->required();
  command->add_option("--set", options->overrides, "override a key of the experiment file: --set seeds=1 (repeatable)");
  command->add_option("--run-dir", options->run_dir, "experiment folder (default: the file's run_dir)");
  command->add_option("--only", options->only, "run only this configuration (repeatable); the report covers all");
  command->add_option("--shard", options->shard,
                      "run the I-th of N disjoint parts of the runs (I/N, e.g. 2/4); the last to finish merges the "
                      "report. Under mpirun each rank runs its own shard");
  command->add_flag("--report-only", options->report_only, "rebuild the report from the finished runs, run nothing");
  command->add_flag("--open-test-set", options->open_test_set,
                    "evaluate the sealed test sets (test-rooms, hand-made-rooms): once, for the final claim, after every choice is "
                    "made");
  command->add_flag("--shared-only", options->shared_only,
                    "prepare the shared dataset, autoencoder, rooms and episodes files only (before a job array of shards; "
                    "it draws a sealed set's episodes, so that their file's hash is committed before the set is opened)");
  command->add_flag("--list", options->list, "print the planned runs and whether each is finished, run nothing");
  command->callback([options] {
    const StopOnSignal graceful_stop;  // Ctrl-C or SIGTERM: checkpoint, then say how to resume
    exp::ExperimentConfig experiment = exp::load_experiment(options->file, options->overrides);
    if (!options->run_dir.empty()) experiment.run_dir = options->run_dir;
    exp::Shard shard = options->shard.empty() ? exp::Shard{} : exp::parse_shard(options->shard);
    // Under mpirun the ranks are the shards: each trains its runs alone, not data-parallel with the others.
    std::optional<mpi::Solo> solo;
    if (mpi::active()) {
      if (shard.active()) fail("experiment: under mpirun leave out --shard: rank R runs shard R+1 of the ranks");
      if (options->list || options->report_only) fail("experiment: --list and --report-only run without mpirun");
      shard = {mpi::rank() + 1, mpi::size()};
      solo.emplace();
    }
    if (options->list) {
      const auto root = std::filesystem::absolute(experiment.run_dir).lexically_normal();
      const auto runs = exp::plan_runs(experiment, root);
      const auto order = exp::run_order(runs);
      for (std::size_t p = 0; p < order.size(); ++p) {
        if (!exp::in_shard(p, shard)) continue;
        const auto& run = runs[order[p]];
        std::cout << experiment.configs[run.entry].name << " " << run.rules << " seed " << run.seed << ": "
                  << (std::filesystem::exists(exp::result_file(run)) ? "finished" : "to run") << "  "
                  << run.folder.string() << "\n";
      }
      return;
    }
    exp::ExperimentOptions run_options;
    run_options.only = options->only;
    run_options.report_only = options->report_only;
    run_options.shard = shard;
    run_options.shared_only = options->shared_only;
    run_options.open_test_set = options->open_test_set;
    run_options.revision = source_revision();
    run_options.command_line = "hernav experiment " + options->file;
    for (const auto& s : options->overrides) run_options.command_line += " --set " + s;
    if (!options->run_dir.empty()) run_options.command_line += " --run-dir " + options->run_dir;
    if (shard.active()) run_options.command_line += " --shard " + shard.str();
    const auto s = exp::run_experiment(experiment, run_options);
    if (options->shared_only) {
      log::info("experiment: the shared dataset and autoencoder are ready (", s.seconds, " s)");
      return;
    }
    log::info("experiment: ", s.finished, " of ", s.runs, " runs finished (", s.ran_now, " in this call, ", s.seconds,
              " s); ",
              s.report_dir.empty() ? "the last shard to finish writes the report (or --report-only, at any time)"
                                   : "report in " + s.report_dir.string());
  });
}

}  // namespace hernav::cli
