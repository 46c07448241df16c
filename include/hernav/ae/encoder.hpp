// The frozen encoder the agent sees through: an autoencoder checkpoint's encoder half and its
// normaliser, mapping RGB8 frames to latent codes.
#pragma once
#include <filesystem>
#include <memory>
#include <string>

#include "hernav/ae/autoencoder.hpp"
#include "hernav/ae/normalizer.hpp"
#include "hernav/nn/precision.hpp"

namespace hernav::ae {

class FrozenEncoder {
 public:
  // Loads `checkpoint` with the architecture it was made for (whatever a config's ae.model says:
  // that is what train-ae trains). Its products run in `precision` (resolved): every place that
  // encodes a run's frames for its agent (training, evaluation, Python) passes the same.
  explicit FrozenEncoder(const std::filesystem::path& checkpoint, nn::Precision precision = nn::Precision::fp32);

  int latent_size() const { return model_->config().latent; }
  // The autoencoder run that wrote the checkpoint (nn::run_id_of); may be empty.
  const std::string& run_id() const { return run_id_; }
  const std::filesystem::path& file() const { return file_; }
  nn::Precision precision() const { return precision_; }
  // Encodes frames (RGB8, width x height, resized as needed) into `out`: frames.size() x latent.
  void encode(const std::vector<const std::uint8_t*>& frames, int width, int height, float* out);

 private:
  std::unique_ptr<Autoencoder<float>> model_;
  Normalizer normalizer_;
  nn::Tensor<float> input_;
  std::string run_id_;
  std::filesystem::path file_;
  nn::Precision precision_;
};

}  // namespace hernav::ae
