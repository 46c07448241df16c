// The activations of the autoencoder's oneDNN path (nn/precision.hpp): bf16, or fp32 where its
// convolutions run on oneDNN. An Nhwc<A> has the logical shape (N, C, H, W) of its NCHW twin but
// stores its elements in NHWC order, the order oneDNN's convolutions read and write fastest, so
// they pass from layer to layer with no conversion. A type of its own, so that no NHWC tensor
// reaches a layer that reads NCHW; the layers' oneDNN overloads take and give them, and a network
// converts at its boundaries (images, the dense layers, the loss) with to_nhwc and to_nchw.
#pragma once
#include "hernav/nn/bf16.hpp"
#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

template <class A>  // bfloat16 or float
class Nhwc {
 public:
  Nhwc() = default;
  explicit Nhwc(const Shape& shape) : values_(shape) {}
  void resize(const Shape& shape) { values_.resize(shape); }
  const Shape& shape() const { return values_.shape(); }
  int dim(int i) const { return values_.dim(i); }
  std::size_t size() const { return values_.size(); }
  A* data() { return values_.data(); }
  const A* data() const { return values_.data(); }

 private:
  Tensor<A> values_;
};

// fp32 (N, C, H, W) in NCHW order to A in NHWC order (bf16 rounded to nearest even), and back.
template <class A>
void to_nhwc(const Tensor<float>& nchw, Nhwc<A>& nhwc);
template <class A>
void to_nchw(const Nhwc<A>& nhwc, Tensor<float>& nchw);

// The gradients in flight during a backward pass of the oneDNN path, shared by all of a
// network's layers: a residual block needs three at once (its output gradient, and two of its
// layers'), so three buffers, each as large as the largest gradient, serve the whole network in
// place of one per layer (in bf16 at 256x256 that is 200 MB instead of about 500).
template <class A>
class GradientBuffers {
 public:
  // A buffer that holds neither of these gradients (either may be null or not one of ours).
  Nhwc<A>& spare(const Nhwc<A>* busy, const Nhwc<A>* also_busy = nullptr);

 private:
  Nhwc<A> buffers_[3];
};

}  // namespace hernav::nn
