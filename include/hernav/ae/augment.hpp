// Training-time augmentation of the autoencoder's normalised input batches: left-right mirroring
// and a per-image colour jitter. The autoencoder reconstructs what it is given, so the target is
// the augmented image too; the point is that it learns rooms in general rather than the look of
// the training rooms (docs/autoencoder.md, the validation/training loss ratio).
#pragma once
#include "hernav/core/config_schema.hpp"
#include "hernav/core/rng.hpp"
#include "hernav/nn/tensor.hpp"

namespace hernav::ae {

struct AugmentConfig {
  bool flip = false;       // mirror each image left-right with probability 1/2
  double brightness = 0;   // add U(-b, b) per image and channel (normalised units: standard deviations)
  double contrast = 0;     // scale by 1 + U(-c, c) per image and channel

  bool any() const { return flip || brightness > 0 || contrast > 0; }

  template <class V>
  void visit(V& v) {
    v.field("flip", flip, "mirror half the training images left-right");
    v.field("brightness", brightness, "per-image colour offset U(-b, b) in standard deviations (0: off)",
            config::Range{0.0, 10.0});
    v.field("contrast", contrast, "per-image colour scale 1 + U(-c, c) (0: off)", config::Range{0.0, 0.99});
  }
};

// Augments a batch (N, 3, H, W) in place; draws from `rng` only what the enabled parts need.
void augment_batch(nn::Tensor<float>& x, const AugmentConfig& config, Rng& rng);

}  // namespace hernav::ae
