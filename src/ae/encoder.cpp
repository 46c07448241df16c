#include "hernav/ae/encoder.hpp"

#include <algorithm>

#include "hernav/ae/ae_checkpoint.hpp"
#include "hernav/core/error.hpp"

namespace hernav::ae {

FrozenEncoder::FrozenEncoder(const std::filesystem::path& checkpoint, nn::Precision precision) : file_(checkpoint), precision_(precision) {
  if (!std::filesystem::exists(checkpoint))
    fail(checkpoint.string(), ": autoencoder checkpoint not found (run `hernav train-ae` first)");
  const nn::Checkpoint c = nn::Checkpoint::load(checkpoint);
  model_ = std::make_unique<Autoencoder<float>>(get_architecture(c, checkpoint.string()));
  normalizer_ = get_model(c, checkpoint.string(), *model_);
  model_->set_precision(precision);
  run_id_ = nn::run_id_of(c);
}

void FrozenEncoder::encode(const std::vector<const std::uint8_t*>& frames, int width, int height, float* out) {
  normalizer_.to_input(frames, width, height, model_->config().resolution, input_);
  const nn::Tensor<float>& z = model_->encode(input_);
  std::copy_n(z.data(), z.size(), out);
}

}  // namespace hernav::ae
