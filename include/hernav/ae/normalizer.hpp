// Frames into network inputs: resized to the model's resolution and normalised to zero mean and
// unit variance per channel, with statistics of the training split (stored in the checkpoint).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "hernav/ae/frame_dataset.hpp"
#include "hernav/nn/tensor.hpp"

namespace hernav::ae {

class Normalizer {
 public:
  Normalizer() = default;
  Normalizer(std::array<float, 3> mean, std::array<float, 3> stddev) : mean_(mean), std_(stddev) {}
  static Normalizer fit(const FrameDataset& train);

  // Writes frames (RGB8, width x height) as one NCHW batch of `resolution`-sided images.
  void to_input(const std::vector<const std::uint8_t*>& frames, int width, int height, int resolution,
                nn::Tensor<float>& out) const;
  // One normalised image (channel-major) back to RGB8 for pictures.
  void to_rgb(const float* chw, int resolution, std::uint8_t* rgb) const;

  const std::array<float, 3>& mean() const { return mean_; }
  const std::array<float, 3>& stddev() const { return std_; }

 private:
  std::array<float, 3> mean_{0.5f, 0.5f, 0.5f};
  std::array<float, 3> std_{0.25f, 0.25f, 0.25f};
};

}  // namespace hernav::ae
