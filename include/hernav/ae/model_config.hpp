// Sizes of the convolutional autoencoder (thesis table A.3 by default): `ae.model` in a config.
#pragma once
#include <vector>

#include "hernav/core/config_schema.hpp"

namespace hernav::ae {

struct ModelConfig {
  int resolution = 256;          // square input images, resolution x resolution
  int channels = 3;              // RGB
  int latent = 512;              // the code the DRQN sees
  int bottleneck_channels = 16;  // the decoder starts from bottleneck_channels x side x side
  std::vector<double> encoder_widths{4, 8, 16, 32, 64, 128};
  std::vector<double> encoder_strides{2, 2, 2, 2, 2, 1};
  std::vector<double> decoder_widths{256, 128, 64, 32, 16, 3};
  std::vector<double> decoder_strides{2, 2, 2, 2, 2, 1};
  bool linear_path = false;  // a linear autoencoder (tied weights) beside the convolutions

  template <class V>
  void visit(V& v) {
    v.field("resolution", resolution, "input image side in pixels", config::Range{4, 4096});
    v.field("channels", channels, "image channels", config::Range{1, 4});
    v.field("latent", latent, "latent code size", config::Range{1, 65536});
    v.field("bottleneck_channels", bottleneck_channels, "channels of the decoder's first feature map",
            config::Range{1, 4096});
    v.field("encoder_widths", encoder_widths, "filters of each encoder residual block", config::Range{1, 4096});
    v.field("encoder_strides", encoder_strides, "stride (1 or 2) of each encoder block", config::Range{1, 2});
    v.field("decoder_widths", decoder_widths, "filters of each decoder block; the last is `channels`",
            config::Range{1, 4096});
    v.field("decoder_strides", decoder_strides, "upsampling (1 or 2) of each decoder block", config::Range{1, 2});
    v.field("linear_path", linear_path,
            "add a linear autoencoder beside the convolutions (not in table A.3): code += W pixels, "
            "reconstruction += W^T code, one weight both ways as PCA's; the model then holds PCA's code as a special "
            "case (docs/autoencoder.md)");
  }

  // Checks the keys that depend on each other; an Error naming `where` (the config) otherwise.
  void validate(const char* where = "ae.model") const;
  // The encoder's output side (resolution / product of encoder strides).
  int side() const;
  std::vector<int> ints(const std::vector<double>& list) const;
};

}  // namespace hernav::ae
