// What an autoencoder checkpoint holds: the model's sizes (checked on load), its parameters and
// normaliser, and for ae_latest.ckpt the training state (Adam, iteration, RNG, loss history).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "hernav/ae/autoencoder.hpp"
#include "hernav/ae/normalizer.hpp"
#include "hernav/nn/checkpoint.hpp"

namespace hernav::ae {

struct LossHistory {
  std::vector<std::int64_t> iteration;
  std::vector<double> train;
  std::vector<double> validation;  // held-out frames of the training rooms; NaN where not evaluated
  std::vector<double> test;        // the test rooms (the dataset's val split); NaN where not evaluated
  std::vector<double> validation_psnr, test_psnr;  // the same evaluations' PSNR in dB; NaN where none
};

void put_model(nn::Checkpoint& c, const Autoencoder<float>& model, const Normalizer& normalizer);
// The architecture the checkpoint's model has. Keys added since it was written take their
// defaults: a checkpoint from before `linear_path` holds a model without the linear path.
ModelConfig get_architecture(const nn::Checkpoint& c, const std::string& file);
// Loads parameters and normaliser; an Error naming the file when the checkpoint was made for a
// different architecture than `model`'s config.
Normalizer get_model(const nn::Checkpoint& c, const std::string& file, Autoencoder<float>& model);

void put_history(nn::Checkpoint& c, const LossHistory& history);
LossHistory get_history(const nn::Checkpoint& c);

}  // namespace hernav::ae
