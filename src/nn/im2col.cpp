#include "hernav/nn/im2col.hpp"

#include <algorithm>

namespace hernav::nn {
namespace {

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// The output columns [lo, hi) of a row whose input column ox * stride + shift stays inside [0, width).
void valid_range(int width, int out_width, int stride, int shift, int& lo, int& hi) {
  lo = shift >= 0 ? 0 : floor_div(-shift + stride - 1, stride);
  hi = std::min(out_width, floor_div(width - 1 - shift, stride) + 1);
  lo = std::min(lo, out_width);
  hi = std::max(hi, lo);
}

// Walks every (tap column, output row) pair once; `row` gets the destination row, the source
// row (nullptr when it lies in the padding), the valid column range and the column shift.
template <class F>
void for_each_row(const ConvGeometry& g, int row0, int row1, long ld, F&& row) {
  const int k = ConvGeometry::kernel;
  for (int c = 0; c < g.channels; ++c)
    for (int ky = 0; ky < k; ++ky)
      for (int kx = 0; kx < k; ++kx) {
        const long column = (static_cast<long>(c) * k + ky) * k + kx;
        const int shift = kx - g.pad;
        int lo, hi;
        valid_range(g.width, g.out_width, g.stride, shift, lo, hi);
        for (int oy = row0; oy < row1; ++oy) {
          const int iy = oy * g.stride - g.pad + ky;
          const long dst = column * ld + static_cast<long>(oy - row0) * g.out_width;
          const long src = iy >= 0 && iy < g.height ? (static_cast<long>(c) * g.height + iy) * g.width : -1;
          row(dst, src, lo, hi, shift);
        }
      }
}

}  // namespace

namespace {
long tile_bytes = 1L << 19;
}  // namespace

long conv_tile_bytes() { return tile_bytes; }
void set_conv_tile_bytes(long bytes) { tile_bytes = bytes; }

int conv_out_size(int size, int stride, int pad) { return (size + 2 * pad - ConvGeometry::kernel) / stride + 1; }

int ConvGeometry::tile_rows(int scalar_bytes) const {
  const long budget = tile_bytes;
  const long per_row = static_cast<long>(taps()) * out_width * scalar_bytes;
  return static_cast<int>(std::clamp<long>(budget / std::max(per_row, 1L), 1, out_height));
}

template <class T>
void im2col(const T* image, const ConvGeometry& g, int row0, int row1, T* columns, long ld) {
  const int s = g.stride, wo = g.out_width;
  for_each_row(g, row0, row1, ld, [&](long dst, long src, int lo, int hi, int shift) {
    T* d = columns + dst;
    if (src < 0) {
      std::fill(d, d + wo, T(0));
      return;
    }
    const T* in = image + src + shift;
    std::fill(d, d + lo, T(0));
    if (s == 1)
      for (int ox = lo; ox < hi; ++ox) d[ox] = in[ox];
    else if (s == 2)  // a constant stride lets the compiler vectorise the gather
      for (int ox = lo; ox < hi; ++ox) d[ox] = in[ox * 2];
    else
      for (int ox = lo; ox < hi; ++ox) d[ox] = in[ox * s];
    std::fill(d + hi, d + wo, T(0));
  });
}

template <class T>
void col2im(const T* columns, const ConvGeometry& g, int row0, int row1, T* image, long ld) {
  const int s = g.stride;
  for_each_row(g, row0, row1, ld, [&](long dst, long src, int lo, int hi, int shift) {
    if (src < 0) return;
    const T* d = columns + dst;
    T* out = image + src + shift;
    if (s == 1)
      for (int ox = lo; ox < hi; ++ox) out[ox] += d[ox];
    else if (s == 2)
      for (int ox = lo; ox < hi; ++ox) out[ox * 2] += d[ox];
    else
      for (int ox = lo; ox < hi; ++ox) out[ox * s] += d[ox];
  });
}

template void im2col(const float*, const ConvGeometry&, int, int, float*, long);
template void im2col(const double*, const ConvGeometry&, int, int, double*, long);
template void col2im(const float*, const ConvGeometry&, int, int, float*, long);
template void col2im(const double*, const ConvGeometry&, int, int, double*, long);

}  // namespace hernav::nn
