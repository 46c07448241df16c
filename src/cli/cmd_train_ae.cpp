// `hernav train-ae [config.yaml]`: trains the autoencoder on the run's dataset.
#include "hernav/cli/cli.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/stop_request.hpp"
#include "hernav/pipeline/run_dir.hpp"
#include "hernav/pipeline/stages.hpp"

namespace hernav::cli {

void add_train_ae_command(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    bool restart = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand("train-ae", "train the convolutional autoencoder on the collected frames");
  add_config_options(*command, options->config, /*with_run_dir=*/true);
  command->add_flag("--restart", options->restart, "start from scratch even if the run folder has ae_latest.ckpt");
  command->callback([options] {
    const StopOnSignal graceful_stop;  // Ctrl-C or SIGTERM: checkpoint, then say how to resume
    Config config = options->config.load();
    if (options->restart) config.ae.train.resume = false;
    const auto s = pipeline::train_ae(config);
    log::info("train-ae: ae_best.ckpt (iteration ", s.best_iteration, ") on fixed subsets: loss ", s.train_loss,
              " train, ", s.validation_loss, " validation (held-out frames), ", s.test_loss, " test (unseen rooms); PSNR ",
              s.train_psnr_db, " / ", s.validation_psnr_db, " / ", s.test_psnr_db, " dB; ", s.seconds,
              " s; outputs in ", pipeline::run_folder(config).string());
  });
}

}  // namespace hernav::cli
