#include "hernav/task/depth_strip.hpp"

#include <algorithm>
#include <limits>

#include "hernav/core/error.hpp"

namespace hernav::task {

void pool_depth_strip(const float* depth, int width, int height, const DepthStripConfig& config, float* out) {
  if (!config.on()) return;
  if (width < config.columns || height < config.rows)
    fail("rl.depth_strip: ", config.columns, " x ", config.rows, " blocks need an image at least that large, got ",
         width, " x ", height);
  const auto max_m = static_cast<float>(config.max_m);
  for (int r = 0; r < config.rows; ++r) {
    const int y0 = r * height / config.rows, y1 = (r + 1) * height / config.rows;
    for (int c = 0; c < config.columns; ++c) {
      const int x0 = c * width / config.columns, x1 = (c + 1) * width / config.columns;
      float nearest = std::numeric_limits<float>::infinity();
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) nearest = std::min(nearest, depth[static_cast<std::size_t>(y) * width + x]);
      *out++ = std::min(nearest, max_m) / max_m;
    }
  }
}

}  // namespace hernav::task
