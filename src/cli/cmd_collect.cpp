// `hernav collect [config.yaml]`: the autoencoder's frame dataset, from random-policy rollouts.
#include "hernav/cli/cli.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/stop_request.hpp"
#include "hernav/pipeline/stages.hpp"

namespace hernav::cli {

void add_collect_command(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    bool force = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand("collect", "collect camera frames for the autoencoder (train/test split by scene)");
  add_config_options(*command, options->config, /*with_run_dir=*/true);
  command->add_flag("--force", options->force, "replace an existing dataset (same as --set dataset.overwrite=true)");
  command->callback([options] {
    const StopOnSignal graceful_stop;  // Ctrl-C or SIGTERM: stop between scenes, leaving no partial dataset
    Config config = options->config.load();
    if (options->force) config.dataset.overwrite = true;
    const auto summary = pipeline::collect(config);
    log::info("collect: ", summary.train_frames, " training frames from ", summary.train_scenes, " scenes, ",
              summary.test_frames, " test frames from ", summary.test_scenes, " scenes in ", summary.dir.string());
  });
}

}  // namespace hernav::cli
