#include "hernav/ae/linear_start.hpp"

#include <algorithm>

#include "hernav/core/error.hpp"
#include "hernav/nn/randomized_svd.hpp"

namespace hernav::ae {
namespace {

// Frames [begin, end) of `which` as rows of normalised inputs, into `out`.
void read_inputs(const FrameDataset& frames, const std::vector<std::size_t>& which, const Normalizer& normalizer,
                 int resolution, long begin, long end, nn::Tensor<float>& out) {
  std::vector<const std::uint8_t*> batch;
  for (long i = begin; i < end; ++i) batch.push_back(frames.frame(which[static_cast<std::size_t>(i)]));
  normalizer.to_input(batch, frames.width, frames.height, resolution, out);
}

}  // namespace

LinearCode principal_code(const FrameDataset& frames, const std::vector<std::size_t>& which,
                          const Normalizer& normalizer, int resolution, int components, std::uint64_t seed) {
  const long rows = static_cast<long>(which.size());
  const long cols = 3L * resolution * resolution;
  if (components > std::min(rows, cols))
    fail("ae.train.linear_start: pca: ", components, " components need as many training frames, there are ", rows);
  constexpr long kBlock = 512;  // frames normalised at a time: 25 MB at 64²
  LinearCode code;
  code.mean = Eigen::VectorXf::Zero(cols);
  nn::Tensor<float> inputs;
  // The mean in double over blocks, so its rounding does not depend on the frame count's split.
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(cols);
  for (long begin = 0; begin < rows; begin += kBlock) {
    const long end = std::min(rows, begin + kBlock);
    read_inputs(frames, which, normalizer, resolution, begin, end, inputs);
    sum += Eigen::Map<const Eigen::MatrixXf>(inputs.data(), cols, end - begin).cast<double>().rowwise().sum();
  }
  code.mean = (sum / double(std::max(1L, rows))).cast<float>();
  nn::RowBlocks x;
  x.rows = rows;
  x.cols = cols;
  x.block = kBlock;
  x.read = [&](long begin, long end, float* out) {
    read_inputs(frames, which, normalizer, resolution, begin, end, inputs);
    Eigen::Map<Eigen::MatrixXf>(out, cols, end - begin) =
        Eigen::Map<const Eigen::MatrixXf>(inputs.data(), cols, end - begin).colwise() - code.mean;
  };
  constexpr int kOversampling = 10;
  const int oversampling = static_cast<int>(std::min<long>(kOversampling, std::min(rows, cols) - components));
  const nn::TruncatedSvd svd = nn::randomized_svd(x, components, seed, oversampling);
  code.basis = svd.vectors;
  code.variance = svd.values.array().square() / float(std::max(1L, rows - 1));
  return code;
}

}  // namespace hernav::ae
