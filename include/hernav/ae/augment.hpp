// Training-time augmentation of the autoencoder's normalised input batches: left-right mirroring
// and a per-image colour jitter. The autoencoder reconstructs what it is given, so the target is
// the augmented image too; the point is that it learns rooms in general rather than the look of
// the training rooms (experiments/autoencoder-probes/, the validation/training loss ratio).
#pragma once
#include "hernav/ae/augment_config.hpp"
#include "hernav/core/rng.hpp"
#include "hernav/nn/tensor.hpp"

namespace hernav::ae {

// Augments a batch (N, 3, H, W) in place; draws from `rng` only what the enabled parts need.
void augment_batch(nn::Tensor<float>& x, const AugmentConfig& config, Rng& rng);

}  // namespace hernav::ae
