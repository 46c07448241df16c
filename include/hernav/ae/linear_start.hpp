// The linear path's closed-form start: the principal components of the training frames as the
// autoencoder sees them (normalised, at its resolution), found by a randomised SVD over the
// frames read a block at a time (nn/randomized_svd.hpp). PCA's code is the best linear code of
// its size in the squared error the autoencoder is trained on, so training starts there.
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "hernav/ae/frame_dataset.hpp"
#include "hernav/ae/normalizer.hpp"

namespace hernav::ae {

struct LinearCode {
  Eigen::MatrixXf basis;    // inputs x components: the leading principal directions, orthonormal
  Eigen::VectorXf mean;     // inputs: the mean input
  Eigen::VectorXf variance;  // components: the variance of the frames along each direction
};

// The `components` leading principal components of frames[which] (`which` the training frames)
// as normalised `resolution`-sided inputs. Seeded; the same bits on one thread or several.
LinearCode principal_code(const FrameDataset& frames, const std::vector<std::size_t>& which,
                          const Normalizer& normalizer, int resolution, int components, std::uint64_t seed);

}  // namespace hernav::ae
