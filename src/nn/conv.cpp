// GCC 12 reports a false "maybe uninitialized" inside Eigen's AVX-512 GEMM packing (_mm256_undefined_pd);
// the pragma must precede the Eigen headers.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "hernav/nn/conv.hpp"

#include <omp.h>

#include <algorithm>

namespace hernav::nn {
namespace {

template <class T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
// A block of rows of an image stored channel-major: (pixels x channels) with a channel stride.
template <class T>
using Strided = Eigen::Map<Mat<T>, 0, Eigen::OuterStride<>>;
template <class T>
using ConstStrided = Eigen::Map<const Mat<T>, 0, Eigen::OuterStride<>>;

template <class T>
void ensure(std::vector<T, Eigen::aligned_allocator<T>>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}

template <class T>
void prepare(std::vector<ConvScratch<T>>& scratch) {
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  if (scratch.size() < threads) scratch.resize(threads);
}

// Sums the threads' gradient accumulators into the network's gradient buffer.
template <class T>
void reduce_grads(std::vector<ConvScratch<T>>& scratch, int used, T* dst, std::size_t n) {
  for (int t = 0; t < used; ++t) {
    const T* g = scratch[static_cast<std::size_t>(t)].grads.data();
    for (std::size_t i = 0; i < n; ++i) dst[i] += g[i];
  }
}

// Parallel regions only where there is work enough to pay for waking the other threads.
bool worth_threads(int images, double flops) { return images > 1 && flops > 2e6; }

void check_input(const char* layer, const Shape& s, int channels) {
  if (s.rank() != 4 || s[1] != channels)
    fail(layer, ": expected input [N, ", channels, ", H, W], got ", s.str());
}

}  // namespace

// ---------------------------------------------------------------------------------- Conv2d

template <class T>
Conv2d<T>::Conv2d(Params<T>& params, const std::string& name, int in_channels, int out_channels, int stride)
    : params_(params), in_(in_channels), out_(out_channels), stride_(stride) {
  weight_ = params.add(name + ".weight", {out_, in_, 3, 3});
  bias_ = params.add(name + ".bias", {out_});
}

template <class T>
void Conv2d<T>::init(Rng& rng) {
  init_he_normal(std::span<T>(params_.value(weight_), weight_.size), in_ * 9, rng);
  std::fill_n(params_.value(bias_), bias_.size, T(0));
}

template <class T>
ConvGeometry Conv2d<T>::geometry(const Shape& s) const {
  ConvGeometry g;
  g.channels = in_, g.height = s[2], g.width = s[3], g.stride = stride_, g.pad = 1;
  g.out_height = conv_out_size(g.height, stride_, 1), g.out_width = conv_out_size(g.width, stride_, 1);
  return g;
}

template <class T>
Shape Conv2d<T>::output_shape(const Shape& s) const {
  check_input("conv2d", s, in_);
  const ConvGeometry g = geometry(s);
  return {s[0], out_, g.out_height, g.out_width};
}

template <class T>
double Conv2d<T>::forward_flops(const Shape& s) const {
  const ConvGeometry g = geometry(s);
  return 2.0 * s[0] * g.out_pixels() * g.taps() * out_;
}

template <class T>
Tensor<T>& Conv2d<T>::forward(const Tensor<T>& x) {
  y_.resize(output_shape(x.shape()));
  input_ = &x;
  const ConvGeometry g = geometry(x.shape());
  const int n_images = x.dim(0), taps = g.taps(), pixels = g.out_pixels(), rows = g.tile_rows(sizeof(T));
  const std::size_t in_size = static_cast<std::size_t>(in_) * g.height * g.width;
  const Eigen::Map<const Mat<T>> w(params_.value(weight_), taps, out_);
  const Eigen::Map<const Vec<T>> b(params_.value(bias_), out_);
  prepare(scratch_);
#pragma omp parallel if (worth_threads(n_images, forward_flops(x.shape())))
  {
    auto& s = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
    ensure(s.columns, static_cast<std::size_t>(rows) * g.out_width * taps);
#pragma omp for schedule(static)
    for (int n = 0; n < n_images; ++n) {
      T* y = y_.data() + static_cast<std::size_t>(n) * out_ * pixels;
      for (int r0 = 0; r0 < g.out_height; r0 += rows) {
        const int r1 = std::min(r0 + rows, g.out_height), p = (r1 - r0) * g.out_width;
        im2col(x.data() + n * in_size, g, r0, r1, s.columns.data());
        const Eigen::Map<const Mat<T>> cols(s.columns.data(), p, taps);
        Strided<T> out(y + static_cast<std::size_t>(r0) * g.out_width, p, out_, Eigen::OuterStride<>(pixels));
        out.noalias() = cols * w;
        out.rowwise() += b.transpose();
      }
    }
  }
  return y_;
}

template <class T>
Tensor<T>& Conv2d<T>::backward(const Tensor<T>& dy) {
  const Tensor<T>& x = *input_;
  if (dy.shape() != y_.shape()) fail("conv2d: gradient shape ", dy.shape().str(), " != output ", y_.shape().str());
  const ConvGeometry g = geometry(x.shape());
  const int n_images = x.dim(0), taps = g.taps(), pixels = g.out_pixels(), rows = g.tile_rows(sizeof(T));
  const std::size_t in_size = static_cast<std::size_t>(in_) * g.height * g.width;
  const std::size_t n_grads = weight_.size + bias_.size;
  const Eigen::Map<const Mat<T>> w(params_.value(weight_), taps, out_);
  if (need_input_grad)
    dx_.resize(x.shape());  // zeroed image by image below, by the thread that owns it
  else
    dx_.resize({});
  prepare(scratch_);
  int used = 1;
#pragma omp parallel if (worth_threads(n_images, forward_flops(x.shape())))
  {
    auto& s = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp single
    used = omp_get_num_threads();
    const std::size_t tile = static_cast<std::size_t>(rows) * g.out_width * taps;
    ensure(s.columns, 2 * tile);
    ensure(s.grads, n_grads);
    std::fill_n(s.grads.data(), n_grads, T(0));
    Eigen::Map<Mat<T>> gw(s.grads.data(), taps, out_);
    Eigen::Map<Vec<T>> gb(s.grads.data() + weight_.size, out_);
#pragma omp for schedule(static)
    for (int n = 0; n < n_images; ++n) {
      const T* d = dy.data() + static_cast<std::size_t>(n) * out_ * pixels;
      if (need_input_grad) std::fill_n(dx_.data() + n * in_size, in_size, T(0));
      for (int r0 = 0; r0 < g.out_height; r0 += rows) {
        const int r1 = std::min(r0 + rows, g.out_height), p = (r1 - r0) * g.out_width;
        im2col(x.data() + n * in_size, g, r0, r1, s.columns.data());
        const Eigen::Map<const Mat<T>> cols(s.columns.data(), p, taps);
        const ConstStrided<T> dout(d + static_cast<std::size_t>(r0) * g.out_width, p, out_, Eigen::OuterStride<>(pixels));
        gw.noalias() += cols.transpose() * dout;
        gb += dout.colwise().sum().transpose();
        if (need_input_grad) {
          Eigen::Map<Mat<T>> dcols(s.columns.data() + tile, p, taps);
          dcols.noalias() = dout * w.transpose();
          col2im(dcols.data(), g, r0, r1, dx_.data() + n * in_size);
        }
      }
    }
  }
  reduce_grads(scratch_, used, params_.grad(weight_), n_grads);  // weight and bias are adjacent
  return dx_;
}

// -------------------------------------------------------------------------- ConvTranspose2d

template <class T>
ConvTranspose2d<T>::ConvTranspose2d(Params<T>& params, const std::string& name, int in_channels, int out_channels,
                                    int stride)
    : params_(params), in_(in_channels), out_(out_channels), stride_(stride) {
  weight_ = params.add(name + ".weight", {in_, out_, 3, 3});
  bias_ = params.add(name + ".bias", {out_});
}

template <class T>
void ConvTranspose2d<T>::init(Rng& rng) {
  init_he_normal(std::span<T>(params_.value(weight_), weight_.size), in_ * 9, rng);
  std::fill_n(params_.value(bias_), bias_.size, T(0));
}

// The geometry of the convolution this layer is the adjoint of: our output is its large side.
template <class T>
ConvGeometry ConvTranspose2d<T>::geometry(const Shape& s) const {
  ConvGeometry g;
  g.channels = out_, g.stride = stride_, g.pad = 1;
  g.out_height = s[2], g.out_width = s[3];
  g.height = s[2] * stride_, g.width = s[3] * stride_;  // (H - 1) s - 2p + 3 + output_padding(s - 1)
  return g;
}

template <class T>
Shape ConvTranspose2d<T>::output_shape(const Shape& s) const {
  check_input("conv_transpose2d", s, in_);
  return {s[0], out_, s[2] * stride_, s[3] * stride_};
}

template <class T>
double ConvTranspose2d<T>::forward_flops(const Shape& s) const {
  const ConvGeometry g = geometry(s);
  return 2.0 * s[0] * g.out_pixels() * g.taps() * in_;
}

template <class T>
Tensor<T>& ConvTranspose2d<T>::forward(const Tensor<T>& x) {
  y_.resize(output_shape(x.shape()));
  input_ = &x;
  const ConvGeometry g = geometry(x.shape());
  const int n_images = x.dim(0), taps = g.taps(), pixels = g.out_pixels(), rows = g.tile_rows(sizeof(T));
  const std::size_t out_plane = static_cast<std::size_t>(g.height) * g.width;
  const Eigen::Map<const Mat<T>> w(params_.value(weight_), taps, in_);
  const T* b = params_.value(bias_);
  prepare(scratch_);
#pragma omp parallel if (worth_threads(n_images, forward_flops(x.shape())))
  {
    auto& s = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
    ensure(s.columns, static_cast<std::size_t>(rows) * g.out_width * taps);
#pragma omp for schedule(static)
    for (int n = 0; n < n_images; ++n) {
      T* y = y_.data() + static_cast<std::size_t>(n) * out_ * out_plane;
      for (int c = 0; c < out_; ++c) std::fill_n(y + c * out_plane, out_plane, b[c]);
      const T* xn = x.data() + static_cast<std::size_t>(n) * in_ * pixels;
      for (int r0 = 0; r0 < g.out_height; r0 += rows) {
        const int r1 = std::min(r0 + rows, g.out_height), p = (r1 - r0) * g.out_width;
        const ConstStrided<T> in(xn + static_cast<std::size_t>(r0) * g.out_width, p, in_, Eigen::OuterStride<>(pixels));
        Eigen::Map<Mat<T>> cols(s.columns.data(), p, taps);
        cols.noalias() = in * w.transpose();
        col2im(cols.data(), g, r0, r1, y);
      }
    }
  }
  return y_;
}

template <class T>
Tensor<T>& ConvTranspose2d<T>::backward(const Tensor<T>& dy) {
  const Tensor<T>& x = *input_;
  if (dy.shape() != y_.shape())
    fail("conv_transpose2d: gradient shape ", dy.shape().str(), " != output ", y_.shape().str());
  const ConvGeometry g = geometry(x.shape());
  const int n_images = x.dim(0), taps = g.taps(), pixels = g.out_pixels(), rows = g.tile_rows(sizeof(T));
  const std::size_t out_plane = static_cast<std::size_t>(g.height) * g.width;
  const std::size_t n_grads = weight_.size + bias_.size;
  const Eigen::Map<const Mat<T>> w(params_.value(weight_), taps, in_);
  if (need_input_grad)
    dx_.resize(x.shape());
  else
    dx_.resize({});
  prepare(scratch_);
  int used = 1;
#pragma omp parallel if (worth_threads(n_images, forward_flops(x.shape())))
  {
    auto& s = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp single
    used = omp_get_num_threads();
    ensure(s.columns, static_cast<std::size_t>(rows) * g.out_width * taps);
    ensure(s.grads, n_grads);
    std::fill_n(s.grads.data(), n_grads, T(0));
    Eigen::Map<Mat<T>> gw(s.grads.data(), taps, in_);
    T* gb = s.grads.data() + weight_.size;
#pragma omp for schedule(static)
    for (int n = 0; n < n_images; ++n) {
      const T* d = dy.data() + static_cast<std::size_t>(n) * out_ * out_plane;
      for (int c = 0; c < out_; ++c)
        gb[c] += Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>>(d + c * out_plane, out_plane).sum();
      const T* xn = x.data() + static_cast<std::size_t>(n) * in_ * pixels;
      for (int r0 = 0; r0 < g.out_height; r0 += rows) {
        const int r1 = std::min(r0 + rows, g.out_height), p = (r1 - r0) * g.out_width;
        im2col(d, g, r0, r1, s.columns.data());
        const Eigen::Map<const Mat<T>> dcols(s.columns.data(), p, taps);
        const ConstStrided<T> in(xn + static_cast<std::size_t>(r0) * g.out_width, p, in_, Eigen::OuterStride<>(pixels));
        gw.noalias() += dcols.transpose() * in;
        if (need_input_grad) {
          Strided<T> dx(dx_.data() + static_cast<std::size_t>(n) * in_ * pixels + static_cast<std::size_t>(r0) * g.out_width,
                        p, in_, Eigen::OuterStride<>(pixels));
          dx.noalias() = dcols * w;
        }
      }
    }
  }
  reduce_grads(scratch_, used, params_.grad(weight_), n_grads);
  return dx_;
}

template class Conv2d<float>;
template class Conv2d<double>;
template class ConvTranspose2d<float>;
template class ConvTranspose2d<double>;

}  // namespace hernav::nn
