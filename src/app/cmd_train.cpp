// `hernav train [config.yaml]`: trains the DRQN agent with hindsight replay.
#include "hernav/app/cli.hpp"
#include "hernav/app/run_dir.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/threads.hpp"
#include "hernav/rl/trainer.hpp"

namespace hernav::app {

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
    Config config = options->config.load();
    if (options->restart) config.rl.train.resume = false;
    set_thread_count(config.threads, config.adapt_threads);
    const auto run = prepare_run_dir(config);
    const auto s = rl::train_agent(config.sim, config.ae.model, config.rl, run, static_cast<std::uint64_t>(config.seed));
    log::info("train: ", s.episodes, " episodes (", s.episodes - s.start_episode, " in this call), ", s.updates,
              " updates, ", s.episodes_per_s, " episodes/s, ", s.updates_per_s, " updates/s, ", s.seconds,
              " s; last greedy success ", s.last_eval.success_rate, "; outputs in ", run.string());
  });
}

}  // namespace hernav::app
