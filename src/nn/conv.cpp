#include "hernav/nn/conv.hpp"

#include <omp.h>

#include <algorithm>
#include <type_traits>

#include "dnnl_conv.hpp"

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

// The weight gradients are summed in fixed shares of a batch's image groups, one share per
// processor cut like OpenMP's static schedule, and the shares added in order: the same bits on
// any thread count, and on as many threads as processors the sums the threads would make.
int share_count(int groups) { return std::max(1, std::min(omp_get_num_procs(), groups)); }

std::pair<int, int> share_groups(int share, int shares, int groups) {
  const int q = groups / shares, r = groups % shares;
  const int first = share * q + std::min(share, r);
  return {first, first + q + (share < r ? 1 : 0)};
}

template <class T>
void prepare_shares(std::vector<GradShare<T>>& shares, int count, std::size_t n) {
  if (shares.size() < static_cast<std::size_t>(count)) shares.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) ensure(shares[static_cast<std::size_t>(i)], n);
}

// Adds the shares' gradients, in order, to the network's gradient buffer.
template <class T>
void reduce_shares(const std::vector<GradShare<T>>& shares, int count, T* dst, std::size_t n) {
  for (int i = 0; i < count; ++i) {
    const T* g = shares[static_cast<std::size_t>(i)].data();
    for (std::size_t j = 0; j < n; ++j) dst[j] += g[j];
  }
}

// How a batch is cut into GEMMs: several whole images stacked into one matrix when images are
// small (so the product has enough rows to be efficient), else row tiles of one image. A group's
// images and tiles always belong to one thread (col2im scatters across tile edges).
struct Plan {
  int group = 1;  // images per GEMM
  int rows = 1;   // small-side rows per tile
  int groups = 0;
};

Plan make_plan(const ConvGeometry& g, int images, int scalar_bytes) {
  Plan plan;
  const long per_image = static_cast<long>(g.taps()) * g.out_pixels() * scalar_bytes;
  // The machine's processors, not the threads now running: the cut (and so the bits of the
  // forward pass) stays the same whatever the thread count.
  const int threads = std::max(1, omp_get_num_procs());
  // Below ~256 GEMM rows Eigen's 48-row kernel runs mostly empty: rather overflow the tile budget.
  const long min_rows = 256;
  if (per_image <= conv_tile_bytes() || g.out_pixels() < min_rows) {
    // At least two groups per thread, handed out dynamically: a thread that the OS preempts (this
    // machine is shared) then delays the batch by one group, not by half of it.
    const int share = (images + 2 * threads - 1) / (2 * threads);
    const long by_budget = conv_tile_bytes() / std::max(per_image, 1L);
    const long by_rows = (min_rows + g.out_pixels() - 1) / g.out_pixels();
    plan.group = static_cast<int>(std::clamp<long>(std::max(by_budget, by_rows), 1, std::max(share, 1)));
    plan.rows = g.out_height;
  } else {
    plan.rows = g.tile_rows(scalar_bytes);
  }
  plan.groups = (images + plan.group - 1) / plan.group;
  return plan;
}

// Rows [offset, offset + p) of each of `channels` planes of `count` images (image_size apart) into
// a (count * p x channels) column-major matrix, and back.
template <class T>
void gather(const T* images, std::size_t image_size, std::size_t plane, std::size_t offset, long p, int count,
            int channels, T* out) {
  const long ld = count * p;
  for (int k = 0; k < count; ++k)
    for (int c = 0; c < channels; ++c)
      std::copy_n(images + k * image_size + c * plane + offset, p, out + c * ld + k * p);
}
template <class T>
void scatter(const T* in, std::size_t image_size, std::size_t plane, std::size_t offset, long p, int count,
             int channels, T* images) {
  const long ld = count * p;
  for (int k = 0; k < count; ++k)
    for (int c = 0; c < channels; ++c) std::copy_n(in + c * ld + k * p, p, images + k * image_size + c * plane + offset);
}

// Parallel regions only where there is work enough to pay for waking the other threads.
bool worth_threads(int images, double flops) { return images > 1 && flops > 2e6; }

void check_input(const char* layer, const Shape& s, int channels) {
  if (s.rank() != 4 || s[1] != channels)
    fail(layer, ": expected input [N, ", channels, ", H, W], got ", s.str());
}


}  // namespace

// ------------------------------------------------------------------------------- DnnlPass

template <class A>
DnnlPass<A>::DnnlPass() = default;
template <class A>
DnnlPass<A>::~DnnlPass() = default;

template <class A>
Nhwc<A>& DnnlPass<A>::forward(bool transposed, const Nhwc<A>& x, const Shape& out, int stride,
                              const Epilogue<A>& epilogue, const float* weight, const float* bias) {
  // A stride-1 transposed convolution runs flipped, a stride-2 one as its adjoint (dnnl_conv.hpp).
  using Kind = typename DnnlConv<A>::Kind;
  const Kind kind = !transposed ? Kind::conv : stride == 1 ? Kind::flipped : Kind::deconv;
  y.resize(out);
  // The primitives for this input shape and epilogue, made the first time they are met
  // (training and evaluation batches differ; each keeps its own); those of this shape made for
  // another thread count are dropped first, so `last` is cleared before.
  last = nullptr;
  for (auto& d : made)
    if (d->fits(x.shape(), epilogue)) last = d.get();
  if (!last) {
    std::erase_if(made, [&](const auto& d) { return d->fits_shape(x.shape(), epilogue); });
    made.push_back(std::make_unique<DnnlConv<A>>(kind, x.shape(), out[1], stride, epilogue));
    last = made.back().get();
  }
  last->forward(x, weight, bias, y, epilogue.skip);
  input = &x;
  return y;
}

template <class A>
void DnnlPass<A>::backward(const char* layer, const Nhwc<A>& dz, Nhwc<A>& dx, bool need_input_grad,
                           float* weight_grad, float* bias_grad) {
  if (!last) fail(layer, ": oneDNN backward without a oneDNN forward");
  if (dz.shape() != y.shape()) fail(layer, ": gradient shape ", dz.shape().str(), " != output ", y.shape().str());
  dx.resize(need_input_grad ? input->shape() : Shape{});
  last->backward(dz, need_input_grad ? &dx : nullptr, weight_grad, bias_grad);
}

template struct DnnlPass<bfloat16>;
template struct DnnlPass<float>;

namespace {

// A layer's oneDNN passes: float layers only (a double layer, for the finite-difference tests,
// has none).
template <class T, class A>
Nhwc<A>& dnnl_forward(const char* layer, bool transposed, DnnlPass<A>& pass, const Nhwc<A>& x, const Shape& out,
                      int stride, const Epilogue<A>& epilogue, const T* weight, const T* bias) {
  if constexpr (!std::is_same_v<T, float>)
    fail(layer, ": oneDNN runs float layers only");
  else
    return pass.forward(transposed, x, out, stride, epilogue, weight, bias);
}

template <class T, class A>
void dnnl_backward(const char* layer, DnnlPass<A>& pass, const Nhwc<A>& dz, Nhwc<A>& dx, bool need_input_grad,
                   T* weight_grad, T* bias_grad) {
  if constexpr (!std::is_same_v<T, float>)
    fail(layer, ": oneDNN runs float layers only");
  else
    pass.backward(layer, dz, dx, need_input_grad, weight_grad, bias_grad);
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
Conv2d<T>::~Conv2d() = default;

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
  const int n_images = x.dim(0), taps = g.taps(), pixels = g.out_pixels();
  const Plan plan = make_plan(g, n_images, sizeof(T));
  const std::size_t in_size = static_cast<std::size_t>(in_) * g.height * g.width;
  const std::size_t out_size = static_cast<std::size_t>(out_) * pixels;
  const Eigen::Map<const Mat<T>> w(params_.value(weight_), taps, out_);
  const Eigen::Map<const Vec<T>> b(params_.value(bias_), out_);
  prepare(scratch_);
#pragma omp parallel if (worth_threads(n_images, forward_flops(x.shape())))
  {
    auto& s = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
    const std::size_t max_rows = static_cast<std::size_t>(plan.group) * plan.rows * g.out_width;
    ensure(s.columns, max_rows * taps);
    ensure(s.staging, max_rows * out_);
#pragma omp for schedule(dynamic, 1)
    for (int group = 0; group < plan.groups; ++group) {
      const int n0 = group * plan.group, count = std::min(plan.group, n_images - n0);
      for (int r0 = 0; r0 < g.out_height; r0 += plan.rows) {
        const int r1 = std::min(r0 + plan.rows, g.out_height);
        const long p = static_cast<long>(r1 - r0) * g.out_width, ld = count * p;
        for (int k = 0; k < count; ++k) im2col(x.data() + (n0 + k) * in_size, g, r0, r1, s.columns.data() + k * p, ld);
        const Eigen::Map<const Mat<T>> cols(s.columns.data(), ld, taps);
        T* y = y_.data() + n0 * out_size;
        if (count == 1) {
          Strided<T> out(y + static_cast<std::size_t>(r0) * g.out_width, p, out_, Eigen::OuterStride<>(pixels));
          out.noalias() = cols * w;
          out.rowwise() += b.transpose();
        } else {
          Eigen::Map<Mat<T>> out(s.staging.data(), ld, out_);
          out.noalias() = cols * w;
          out.rowwise() += b.transpose();
          scatter(s.staging.data(), out_size, pixels, 0, p, count, out_, y);
        }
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
  const int n_images = x.dim(0), taps = g.taps(), pixels = g.out_pixels();
  const Plan plan = make_plan(g, n_images, sizeof(T));
  const std::size_t in_size = static_cast<std::size_t>(in_) * g.height * g.width;
  const std::size_t out_size = static_cast<std::size_t>(out_) * pixels;
  const std::size_t n_grads = weight_.size + bias_.size;
  const Eigen::Map<const Mat<T>> w(params_.value(weight_), taps, out_);
  if (need_input_grad)
    dx_.resize(x.shape());  // zeroed group by group below, by the thread that owns it
  else
    dx_.resize({});
  prepare(scratch_);
  const int shares = share_count(plan.groups);
  prepare_shares(grad_shares_, shares, n_grads);
#pragma omp parallel if (worth_threads(n_images, forward_flops(x.shape())))
  {
    auto& s = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
    const std::size_t max_rows = static_cast<std::size_t>(plan.group) * plan.rows * g.out_width;
    ensure(s.columns, 2 * max_rows * taps);
    ensure(s.staging, max_rows * out_);
    T* dcols_data = s.columns.data() + max_rows * taps;
#pragma omp for schedule(static)
    for (int share = 0; share < shares; ++share) {
      T* share_grads = grad_shares_[static_cast<std::size_t>(share)].data();
      std::fill_n(share_grads, n_grads, T(0));
      Eigen::Map<Mat<T>> gw(share_grads, taps, out_);
      Eigen::Map<Vec<T>> gb(share_grads + weight_.size, out_);
      const auto [first_group, last_group] = share_groups(share, shares, plan.groups);
      for (int group = first_group; group < last_group; ++group) {
        const int n0 = group * plan.group, count = std::min(plan.group, n_images - n0);
        if (need_input_grad) std::fill_n(dx_.data() + n0 * in_size, count * in_size, T(0));
        const T* d = dy.data() + n0 * out_size;
        for (int r0 = 0; r0 < g.out_height; r0 += plan.rows) {
          const int r1 = std::min(r0 + plan.rows, g.out_height);
          const long p = static_cast<long>(r1 - r0) * g.out_width, ld = count * p;
          const std::size_t offset = static_cast<std::size_t>(r0) * g.out_width;
          for (int k = 0; k < count; ++k)
            im2col(x.data() + (n0 + k) * in_size, g, r0, r1, s.columns.data() + k * p, ld);
          const Eigen::Map<const Mat<T>> cols(s.columns.data(), ld, taps);
          if (count > 1) gather(d, out_size, pixels, offset, p, count, out_, s.staging.data());
          const ConstStrided<T> dout(count > 1 ? s.staging.data() : d + offset, ld, out_,
                                     Eigen::OuterStride<>(count > 1 ? ld : pixels));
          gw.noalias() += cols.transpose() * dout;
          gb += dout.colwise().sum().transpose();
          if (need_input_grad) {
            Eigen::Map<Mat<T>> dcols(dcols_data, ld, taps);
            dcols.noalias() = dout * w.transpose();
            for (int k = 0; k < count; ++k)
              col2im(dcols_data + k * p, g, r0, r1, dx_.data() + (n0 + k) * in_size, ld);
          }
        }
      }
    }
  }
  reduce_shares(grad_shares_, shares, params_.grad(weight_), n_grads);  // weight and bias are adjacent
  return dx_;
}

template <class T>
Nhwc<bfloat16>& Conv2d<T>::forward(const Nhwc<bfloat16>& x, const Epilogue<bfloat16>& epilogue) {
  return dnnl_forward("conv2d", false, bf16_, x, output_shape(x.shape()), stride_, epilogue, params_.value(weight_),
                      params_.value(bias_));
}

template <class T>
Nhwc<float>& Conv2d<T>::forward(const Nhwc<float>& x, const Epilogue<float>& epilogue) {
  return dnnl_forward("conv2d", false, f32_, x, output_shape(x.shape()), stride_, epilogue, params_.value(weight_),
                      params_.value(bias_));
}

template <class T>
void Conv2d<T>::backward(const Nhwc<bfloat16>& dz, Nhwc<bfloat16>& dx) {
  dnnl_backward("conv2d", bf16_, dz, dx, need_input_grad, params_.grad(weight_), params_.grad(bias_));
}

template <class T>
void Conv2d<T>::backward(const Nhwc<float>& dz, Nhwc<float>& dx) {
  dnnl_backward("conv2d", f32_, dz, dx, need_input_grad, params_.grad(weight_), params_.grad(bias_));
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
ConvTranspose2d<T>::~ConvTranspose2d() = default;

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
  const int n_images = x.dim(0), taps = g.taps(), pixels = g.out_pixels();
  const Plan plan = make_plan(g, n_images, sizeof(T));
  const std::size_t out_plane = static_cast<std::size_t>(g.height) * g.width, out_size = out_ * out_plane;
  const std::size_t in_size = static_cast<std::size_t>(in_) * pixels;
  const Eigen::Map<const Mat<T>> w(params_.value(weight_), taps, in_);
  const T* b = params_.value(bias_);
  prepare(scratch_);
#pragma omp parallel if (worth_threads(n_images, forward_flops(x.shape())))
  {
    auto& s = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
    const std::size_t max_rows = static_cast<std::size_t>(plan.group) * plan.rows * g.out_width;
    ensure(s.columns, max_rows * taps);
    ensure(s.staging, max_rows * in_);
#pragma omp for schedule(dynamic, 1)
    for (int group = 0; group < plan.groups; ++group) {
      const int n0 = group * plan.group, count = std::min(plan.group, n_images - n0);
      T* y = y_.data() + n0 * out_size;
      for (int k = 0; k < count; ++k)
        for (int c = 0; c < out_; ++c) std::fill_n(y + k * out_size + c * out_plane, out_plane, b[c]);
      const T* xn = x.data() + n0 * in_size;
      for (int r0 = 0; r0 < g.out_height; r0 += plan.rows) {
        const int r1 = std::min(r0 + plan.rows, g.out_height);
        const long p = static_cast<long>(r1 - r0) * g.out_width, ld = count * p;
        const std::size_t offset = static_cast<std::size_t>(r0) * g.out_width;
        if (count > 1) gather(xn, in_size, pixels, offset, p, count, in_, s.staging.data());
        const ConstStrided<T> in(count > 1 ? s.staging.data() : xn + offset, ld, in_,
                                 Eigen::OuterStride<>(count > 1 ? ld : pixels));
        Eigen::Map<Mat<T>> cols(s.columns.data(), ld, taps);
        cols.noalias() = in * w.transpose();
        for (int k = 0; k < count; ++k) col2im(s.columns.data() + k * p, g, r0, r1, y + k * out_size, ld);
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
  const int n_images = x.dim(0), taps = g.taps(), pixels = g.out_pixels();
  const Plan plan = make_plan(g, n_images, sizeof(T));
  const std::size_t out_plane = static_cast<std::size_t>(g.height) * g.width, out_size = out_ * out_plane;
  const std::size_t in_size = static_cast<std::size_t>(in_) * pixels;
  const std::size_t n_grads = weight_.size + bias_.size;
  const Eigen::Map<const Mat<T>> w(params_.value(weight_), taps, in_);
  if (need_input_grad)
    dx_.resize(x.shape());
  else
    dx_.resize({});
  prepare(scratch_);
  const int shares = share_count(plan.groups);
  prepare_shares(grad_shares_, shares, n_grads);
#pragma omp parallel if (worth_threads(n_images, forward_flops(x.shape())))
  {
    auto& s = scratch_[static_cast<std::size_t>(omp_get_thread_num())];
    const std::size_t max_rows = static_cast<std::size_t>(plan.group) * plan.rows * g.out_width;
    ensure(s.columns, max_rows * taps);
    ensure(s.staging, 2 * max_rows * in_);
    T* dx_staging = s.staging.data() + max_rows * in_;
#pragma omp for schedule(static)
    for (int share = 0; share < shares; ++share) {
      T* share_grads = grad_shares_[static_cast<std::size_t>(share)].data();
      std::fill_n(share_grads, n_grads, T(0));
      Eigen::Map<Mat<T>> gw(share_grads, taps, in_);
      T* gb = share_grads + weight_.size;
      const auto [first_group, last_group] = share_groups(share, shares, plan.groups);
      for (int group = first_group; group < last_group; ++group) {
        const int n0 = group * plan.group, count = std::min(plan.group, n_images - n0);
        const T* d = dy.data() + n0 * out_size;
        for (int k = 0; k < count; ++k)
          for (int c = 0; c < out_; ++c)
            gb[c] += Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>>(d + k * out_size + c * out_plane, out_plane)
                         .sum();
        const T* xn = x.data() + n0 * in_size;
        for (int r0 = 0; r0 < g.out_height; r0 += plan.rows) {
          const int r1 = std::min(r0 + plan.rows, g.out_height);
          const long p = static_cast<long>(r1 - r0) * g.out_width, ld = count * p;
          const std::size_t offset = static_cast<std::size_t>(r0) * g.out_width;
          for (int k = 0; k < count; ++k) im2col(d + k * out_size, g, r0, r1, s.columns.data() + k * p, ld);
          const Eigen::Map<const Mat<T>> dcols(s.columns.data(), ld, taps);
          if (count > 1) gather(xn, in_size, pixels, offset, p, count, in_, s.staging.data());
          const ConstStrided<T> in(count > 1 ? s.staging.data() : xn + offset, ld, in_,
                                   Eigen::OuterStride<>(count > 1 ? ld : pixels));
          gw.noalias() += dcols.transpose() * in;
          if (need_input_grad) {
            T* dxn = dx_.data() + n0 * in_size;
            Strided<T> dx(count > 1 ? dx_staging : dxn + offset, ld, in_,
                          Eigen::OuterStride<>(count > 1 ? ld : pixels));
            dx.noalias() = dcols * w;
            if (count > 1) scatter(dx_staging, in_size, pixels, offset, p, count, in_, dxn);
          }
        }
      }
    }
  }
  reduce_shares(grad_shares_, shares, params_.grad(weight_), n_grads);
  return dx_;
}

template <class T>
Nhwc<bfloat16>& ConvTranspose2d<T>::forward(const Nhwc<bfloat16>& x, const Epilogue<bfloat16>& epilogue) {
  return dnnl_forward("conv_transpose2d", true, bf16_, x, output_shape(x.shape()), stride_, epilogue,
                      params_.value(weight_), params_.value(bias_));
}

template <class T>
Nhwc<float>& ConvTranspose2d<T>::forward(const Nhwc<float>& x, const Epilogue<float>& epilogue) {
  return dnnl_forward("conv_transpose2d", true, f32_, x, output_shape(x.shape()), stride_, epilogue,
                      params_.value(weight_), params_.value(bias_));
}

template <class T>
void ConvTranspose2d<T>::backward(const Nhwc<bfloat16>& dz, Nhwc<bfloat16>& dx) {
  dnnl_backward("conv_transpose2d", bf16_, dz, dx, need_input_grad, params_.grad(weight_), params_.grad(bias_));
}

template <class T>
void ConvTranspose2d<T>::backward(const Nhwc<float>& dz, Nhwc<float>& dx) {
  dnnl_backward("conv_transpose2d", f32_, dz, dx, need_input_grad, params_.grad(weight_), params_.grad(bias_));
}

template class Conv2d<float>;
template class Conv2d<double>;
template class ConvTranspose2d<float>;
template class ConvTranspose2d<double>;

}  // namespace hernav::nn
