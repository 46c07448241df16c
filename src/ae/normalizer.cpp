#include "hernav/ae/normalizer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "hernav/core/error.hpp"

namespace hernav::ae {

Normalizer Normalizer::fit(const FrameDataset& train) {
  std::array<double, 3> sum{}, sum2{};
  const std::size_t pixels = train.size() * static_cast<std::size_t>(train.width) * static_cast<std::size_t>(train.height);
  if (pixels == 0) fail("normaliser: the training split has no pixels");
  for (std::size_t i = 0; i < pixels; ++i)
    for (int c = 0; c < 3; ++c) {
      const double v = train.pixels[3 * i + static_cast<std::size_t>(c)] / 255.0;
      sum[static_cast<std::size_t>(c)] += v;
      sum2[static_cast<std::size_t>(c)] += v * v;
    }
  std::array<float, 3> mean{}, stddev{};
  for (std::size_t c = 0; c < 3; ++c) {
    const double m = sum[c] / double(pixels);
    mean[c] = static_cast<float>(m);
    stddev[c] = static_cast<float>(std::sqrt(std::max(1e-8, sum2[c] / double(pixels) - m * m)));
  }
  return Normalizer(mean, stddev);
}

void Normalizer::to_input(const std::vector<const std::uint8_t*>& frames, int width, int height, int resolution,
                          nn::Tensor<float>& out) const {
  const int n = static_cast<int>(frames.size());
  out.resize({n, 3, resolution, resolution});
  const std::size_t plane = static_cast<std::size_t>(resolution) * static_cast<std::size_t>(resolution);
  const bool resize = width != resolution || height != resolution;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    cv::Mat source(height, width, CV_8UC3, const_cast<std::uint8_t*>(frames[static_cast<std::size_t>(i)]));
    cv::Mat sized;
    if (resize)
      cv::resize(source, sized, cv::Size(resolution, resolution), 0, 0, cv::INTER_AREA);
    else
      sized = source;
    float* image = out.data() + static_cast<std::size_t>(i) * 3 * plane;
    for (std::size_t p = 0; p < plane; ++p)
      for (std::size_t c = 0; c < 3; ++c)
        image[c * plane + p] = (sized.data[3 * p + c] / 255.0f - mean_[c]) / std_[c];
  }
}

void Normalizer::to_rgb(const float* chw, int resolution, std::uint8_t* rgb) const {
  const std::size_t plane = static_cast<std::size_t>(resolution) * static_cast<std::size_t>(resolution);
  for (std::size_t p = 0; p < plane; ++p)
    for (std::size_t c = 0; c < 3; ++c) {
      const float v = (chw[c * plane + p] * std_[c] + mean_[c]) * 255.0f;
      rgb[3 * p + c] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
}

}  // namespace hernav::ae
