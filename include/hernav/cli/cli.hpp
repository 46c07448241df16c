// The `hernav` command line. Each command is one file under src/cli/ that adds itself to the
// CLI11 app through one of the add_*_command functions below; main() only calls run_cli().
#pragma once
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "hernav/cli/run_cli.hpp"
#include "hernav/pipeline/config.hpp"

namespace hernav::cli {

using pipeline::Config;

// Options shared by every command that reads a config: [config.yaml] --set ... [--run-dir].
struct ConfigOptions {
  std::string file;
  std::vector<std::string> overrides;
  std::string run_dir;  // empty: the config's run_dir

  // Loads the config these options name, with --run-dir applied.
  Config load() const;
  // The same, but with no config file given and a --run-dir that holds a run, that run's own
  // config (config.resolved.yaml), then --set: what a finished run is evaluated with.
  Config load_for_run() const;
};

// Adds the positional config and --set (and --run-dir when `with_run_dir`) to a command.
void add_config_options(CLI::App& command, ConfigOptions& options, bool with_run_dir);

void add_config_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_map_command(CLI::App& app);
void add_gen_scenes_command(CLI::App& app);
void add_collect_command(CLI::App& app);
void add_train_ae_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_episodes_command(CLI::App& app);
void add_experiment_command(CLI::App& app);
void add_bench_command(CLI::App& app);

// `hernav bench <what>`: each benchmark adds itself to the bench command.
void add_bench_sim(CLI::App& bench);
void add_bench_nn(CLI::App& bench);
void add_bench_drqn(CLI::App& bench);

}  // namespace hernav::cli
