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
    log::info("train-ae: final model on fixed subsets: training loss ", s.final_train_eval_loss, ", validation loss ",
              s.final_val_eval_loss, " (ratio ", s.final_val_eval_loss / s.final_train_eval_loss, "; best validation ",
              s.best_val_loss, "), PSNR ", s.train_psnr_db, " / ", s.val_psnr_db, " dB, ", s.seconds,
              " s; outputs in ", pipeline::run_folder(config).string());
  });
}

}  // namespace hernav::cli
