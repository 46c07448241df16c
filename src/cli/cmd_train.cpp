// `hernav train [config.yaml]`: trains the DRQN agent with hindsight replay.
#include "hernav/cli/cli.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/stop_request.hpp"
#include "hernav/pipeline/run_dir.hpp"
#include "hernav/pipeline/stages.hpp"

namespace hernav::cli {

void add_train_command(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    bool restart = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand("train", "train the DRQN navigation agent (needs train-ae's encoder)");
  add_config_options(*command, options->config, /*with_run_dir=*/true);
  command->add_flag("--restart", options->restart, "start from scratch even if the run folder has agent_latest.ckpt");
  command->callback([options] {
    const StopOnSignal graceful_stop;  // Ctrl-C or SIGTERM: checkpoint, then say how to resume
    Config config = options->config.load();
    if (options->restart) config.rl.train.resume = false;
    const auto s = pipeline::train(config);
    log::info("train: ", s.episodes, " episodes (", s.episodes - s.start_episode, " in this call), ", s.updates,
              " updates, ", s.episodes_per_s, " episodes/s, ", s.updates_per_s, " updates/s, ", s.seconds,
              " s; last greedy success ", s.last_eval.success_rate, "; outputs in ", pipeline::run_folder(config).string());
  });
}

}  // namespace hernav::cli
