// `hernav experiment FILE [--only NAME] [--report-only] [--list]`: a set of configurations over
// seeds, resumable, with a report folder (results.json, report.md, figures).
#include <iostream>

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
    bool report_only = false;
    bool list = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "experiment", "run a set of configurations over seeds (resumable) and write a report (docs/experiments.md)");
  command->add_option("file", options->file, "experiment file, e.g. configs/table-a4.yaml")->required();
  command->add_option("--set", options->overrides, "override a key of the experiment file: --set seeds=1 (repeatable)");
  command->add_option("--run-dir", options->run_dir, "experiment folder (default: the file's run_dir)");
  command->add_option("--only", options->only, "run only this configuration (repeatable); the report covers all");
  command->add_flag("--report-only", options->report_only, "rebuild the report from the finished runs, run nothing");
  command->add_flag("--list", options->list, "print the planned runs and whether each is finished, run nothing");
  command->callback([options] {
    const StopOnSignal graceful_stop;  // Ctrl-C or SIGTERM: checkpoint, then say how to resume
    // Ranks would each run every configuration into the same folders.
    if (mpi::active()) fail("experiment: run it without mpirun (it runs its configurations one after another)");
    exp::ExperimentConfig experiment = exp::load_experiment(options->file, options->overrides);
    if (!options->run_dir.empty()) experiment.run_dir = options->run_dir;
    if (options->list) {
      const auto root = std::filesystem::absolute(experiment.run_dir).lexically_normal();
      for (const auto& run : exp::plan_runs(experiment, root))
        std::cout << experiment.configs[run.entry].name << " " << run.rules << " seed " << run.seed << ": "
                  << (std::filesystem::exists(exp::result_file(run)) ? "finished" : "to run") << "  "
                  << run.folder.string() << "\n";
      return;
    }
    exp::ExperimentOptions run_options;
    run_options.only = options->only;
    run_options.report_only = options->report_only;
    run_options.revision = source_revision();
    run_options.command_line = "hernav experiment " + options->file;
    for (const auto& s : options->overrides) run_options.command_line += " --set " + s;
    if (!options->run_dir.empty()) run_options.command_line += " --run-dir " + options->run_dir;
    const auto s = exp::run_experiment(experiment, run_options);
    log::info("experiment: ", s.finished, " of ", s.runs, " runs finished (", s.ran_now, " in this call, ", s.seconds,
              " s); report in ", s.report_dir.string());
  });
}

}  // namespace hernav::cli
