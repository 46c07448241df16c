// `hernav train-ae`: trains the autoencoder on the run's frame dataset. Writes into the run
// folder ae_latest.ckpt (every checkpoint_every iterations, with the optimiser state, so an
// interrupted run resumes), ae_best.ckpt (lowest validation loss), ae_loss.csv, ae_loss.png,
// recon_train.png, recon_val.png and ae_summary.json (final losses of both splits).
#pragma once
#include <filesystem>

#include "hernav/ae/ae_config.hpp"
#include "hernav/nn/precision.hpp"

namespace hernav::ae {

struct TrainSummary {
  std::int64_t iterations = 0;
  double final_train_loss = 0;  // mean over the last eval interval
  double final_val_loss = 0;
  // The final model measured the same way on both splits (fixed subsets, no augmentation): what the
  // validation/training ratio compares. Also written to ae_summary.json.
  double final_train_eval_loss = 0;
  double final_val_eval_loss = 0;
  // PSNR of the final model's reconstructions on the same subsets, pixels in [0, 1].
  double train_psnr_db = 0;
  double val_psnr_db = 0;
  double best_val_loss = 0;
  double seconds = 0;
  bool resumed = false;
};

// `precision` (resolved: fp32 or bf16) is the networks' arithmetic, in training and in its
// validations; weights, Adam and the loss stay fp32, and checkpoints are the same either way.
TrainSummary train_autoencoder(const AeConfig& config, const std::filesystem::path& dataset_dir,
                               const std::filesystem::path& run_dir, std::uint64_t seed,
                               nn::Precision precision = nn::Precision::fp32);

// The files train-ae writes.
std::filesystem::path latest_checkpoint(const std::filesystem::path& run_dir);
std::filesystem::path best_checkpoint(const std::filesystem::path& run_dir);

// The id of the autoencoder run that wrote a checkpoint (core/run_id.hpp), kept in both its
// checkpoints and ae_summary.json; empty for a checkpoint from before run ids.
std::string run_id_of(const std::filesystem::path& checkpoint);

}  // namespace hernav::ae
