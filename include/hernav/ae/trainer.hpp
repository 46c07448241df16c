// `hernav train-ae`: trains the autoencoder on the run's frame dataset. Three kinds of frames:
// train (the training rooms' frames it trains on), validation (a share of the training rooms'
// frames held out, ae.train.validation_frames) and test (the dataset's val split: rooms never
// trained on). Writes into the run folder ae_latest.ckpt (every checkpoint_every iterations, with
// the optimiser state, so an interrupted run resumes), ae_best.ckpt (lowest validation loss:
// chosen without the test rooms), ae_loss.csv, ae_loss.png, recon_train.png,
// recon_validation.png, recon_test.png and ae_summary.json (ae_best.ckpt on each kind).
#pragma once
#include <filesystem>

#include "hernav/ae/ae_config.hpp"
#include "hernav/nn/precision.hpp"

namespace hernav::ae {

struct TrainSummary {
  std::int64_t iterations = 0;
  double final_train_loss = 0;  // mean over the last eval interval
  // ae_best.ckpt (the checkpoint the agents use), measured on fixed subsets of each kind of frame
  // without augmentation; also written to ae_summary.json. Validation is NaN without held-out frames.
  std::int64_t best_iteration = 0;
  double train_loss = 0;
  double validation_loss = 0;
  double test_loss = 0;
  // PSNR of its reconstructions on the same subsets, pixels in [0, 1].
  double train_psnr_db = 0;
  double validation_psnr_db = 0;
  double test_psnr_db = 0;
  double best_selection_loss = 0;  // the loss ae_best.ckpt was chosen by, when it was chosen
  double seconds = 0;
  bool resumed = false;
};

// `precision` (resolved: fp32 or bf16) is the networks' arithmetic, in training and in its
// validations, and `library` (resolved) runs the fp32 convolutions (nn/precision.hpp); weights,
// Adam and the loss stay fp32, and checkpoints are the same either way.
TrainSummary train_autoencoder(const AeConfig& config, const std::filesystem::path& dataset_dir,
                               const std::filesystem::path& run_dir, std::uint64_t seed,
                               nn::Precision precision = nn::Precision::fp32,
                               nn::ConvLibrary library = nn::ConvLibrary::eigen);

}  // namespace hernav::ae
