// Lowering of a 3x3 convolution to a matrix product. The convolution maps a "large" image
// (C x H x W) to a "small" one (K x Ho x Wo) with the given stride and padding; im2col gathers,
// for output rows [row0, row1), a (P x 9C) column-major matrix (P = pixels in those rows, one
// column per input channel and kernel tap), and col2im is its adjoint (scatter-add). A strided
// convolution's backward and a transposed convolution's forward are both col2im of this geometry.
#pragma once

namespace hernav::nn {

struct ConvGeometry {
  int channels = 0, height = 0, width = 0;  // large side
  int out_height = 0, out_width = 0;        // small side
  int stride = 1, pad = 1;
  static constexpr int kernel = 3;

  int taps() const { return channels * kernel * kernel; }
  int out_pixels() const { return out_height * out_width; }
  // Output rows per tile so that one tile of columns stays in the L2 cache.
  int tile_rows(int scalar_bytes) const;
};

// Bytes of im2col columns per tile (default 512 KiB: columns, their gradient and the weights
// share a 2 MiB L2). Tests lower it to
// run the multi-tile paths on small images.
long conv_tile_bytes();
void set_conv_tile_bytes(long bytes);

// The small side's size for a large side of `size` (the convolution's output size).
int conv_out_size(int size, int stride, int pad);

template <class T>
void im2col(const T* image, const ConvGeometry& g, int row0, int row1, T* columns, long ld);
template <class T>
void col2im(const T* columns, const ConvGeometry& g, int row0, int row1, T* image, long ld);

}  // namespace hernav::nn
