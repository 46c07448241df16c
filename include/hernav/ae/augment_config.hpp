// `ae.train.augment`: the autoencoder's training-time augmentation (the batch code is augment.hpp).
#pragma once
#include "hernav/core/config_schema.hpp"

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

}  // namespace hernav::ae
