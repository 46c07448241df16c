#include "hernav/ae/augment.hpp"

#include <algorithm>

namespace hernav::ae {

void augment_batch(nn::Tensor<float>& x, const AugmentConfig& config, Rng& rng) {
  if (!config.any()) return;
  const int n = x.dim(0), channels = x.dim(1), height = x.dim(2), width = x.dim(3);
  const std::size_t plane = static_cast<std::size_t>(height) * static_cast<std::size_t>(width);
  for (int i = 0; i < n; ++i) {
    float* image = x.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(channels) * plane;
    if (config.flip && rng.chance(0.5))
      for (int c = 0; c < channels; ++c)
        for (int row = 0; row < height; ++row) {
          float* line = image + static_cast<std::size_t>(c) * plane + static_cast<std::size_t>(row) * static_cast<std::size_t>(width);
          std::reverse(line, line + width);
        }
    if (config.brightness > 0 || config.contrast > 0)
      for (int c = 0; c < channels; ++c) {
        const float scale = config.contrast > 0 ? static_cast<float>(1 + rng.uniform(-config.contrast, config.contrast)) : 1.0f;
        const float offset = config.brightness > 0 ? static_cast<float>(rng.uniform(-config.brightness, config.brightness)) : 0.0f;
        float* p = image + static_cast<std::size_t>(c) * plane;
        for (std::size_t k = 0; k < plane; ++k) p[k] = p[k] * scale + offset;
      }
  }
}

}  // namespace hernav::ae
