// 3x3 convolutions with padding 1, lowered to Eigen GEMMs by im2col in L2-sized tiles (row tiles
// of large images, groups of small images stacked into one GEMM), OpenMP over the batch.
// Conv2d has torch's weight layout (out, in, 3, 3); ConvTranspose2d has torch's (in, out, 3, 3)
// and, for stride 2, output_padding 1, so it doubles the size exactly (8 -> 16).
// Both cache a pointer to their forward input: keep it alive until backward. With
// set_precision(bf16) (float layers only) both run through oneDNN instead (nn/precision.hpp).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/nn/im2col.hpp"
#include "hernav/nn/params.hpp"
#include "hernav/nn/precision.hpp"
#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

class DnnlConv;  // src/nn/dnnl_conv.hpp

// The order a bf16 layer keeps its activations in memory (the shape stays (N, C, H, W)): nchw at
// a network's boundaries (images, the dense layers, the loss), nhwc between bf16 layers, the
// order oneDNN's AMX convolutions take, so there the operands are only converted to bf16, not
// also reordered. Elementwise layers (activations, residual sums) do not care which. A Tensor
// does not record its order: the network that sets the layers' orders keeps them consistent.
enum class Layout { nchw, nhwc };

// Per-thread scratch of the convolution kernels, reused across calls.
template <class T>
struct ConvScratch {
  std::vector<T, Eigen::aligned_allocator<T>> columns;
  std::vector<T, Eigen::aligned_allocator<T>> staging;  // a group's images gathered into one matrix
};

// The weight and bias gradients of one share of a batch's image groups (conv.cpp).
template <class T>
using GradShare = std::vector<T, Eigen::aligned_allocator<T>>;

template <class T>
class Conv2d {
 public:
  Conv2d(Params<T>& params, const std::string& name, int in_channels, int out_channels, int stride);
  ~Conv2d();
  void init(Rng& rng);
  // fp32 (Eigen, the default) or bf16 (oneDNN, float layers only; resolved, never automatic),
  // with the orders bf16 reads x and writes y in (fp32 is always nchw).
  void set_precision(Precision precision, Layout in = Layout::nchw, Layout out = Layout::nchw);

  Shape output_shape(const Shape& input) const;
  Tensor<T>& forward(const Tensor<T>& x);
  // Adds dL/dweight and dL/dbias to the gradient buffer; returns dL/dx (empty when
  // need_input_grad is false, as for a network's first layer).
  Tensor<T>& backward(const Tensor<T>& dy);
  double forward_flops(const Shape& input) const;  // multiply-adds x 2
  const Tensor<T>& forward_output() const { return y_; }  // as changed in place by an activation

  bool need_input_grad = true;

 private:
  ConvGeometry geometry(const Shape& input) const;
  Params<T>& params_;
  int in_, out_, stride_;
  ParamView weight_, bias_;
  const Tensor<T>* input_ = nullptr;
  Tensor<T> y_, dx_;
  std::vector<ConvScratch<T>> scratch_;
  std::vector<GradShare<T>> grad_shares_;
  Precision precision_ = Precision::fp32;
  Layout in_layout_ = Layout::nchw, out_layout_ = Layout::nchw;
  std::vector<std::unique_ptr<DnnlConv>> dnnl_;  // one per input shape met
};

template <class T>
class ConvTranspose2d {
 public:
  ConvTranspose2d(Params<T>& params, const std::string& name, int in_channels, int out_channels, int stride);
  ~ConvTranspose2d();
  void init(Rng& rng);
  // fp32 (Eigen, the default) or bf16 (oneDNN, float layers only; resolved, never automatic),
  // with the orders bf16 reads x and writes y in (fp32 is always nchw).
  void set_precision(Precision precision, Layout in = Layout::nchw, Layout out = Layout::nchw);

  Shape output_shape(const Shape& input) const;
  Tensor<T>& forward(const Tensor<T>& x);
  Tensor<T>& backward(const Tensor<T>& dy);
  double forward_flops(const Shape& input) const;
  const Tensor<T>& forward_output() const { return y_; }

  bool need_input_grad = true;

 private:
  ConvGeometry geometry(const Shape& input) const;
  Params<T>& params_;
  int in_, out_, stride_;
  ParamView weight_, bias_;
  const Tensor<T>* input_ = nullptr;
  Tensor<T> y_, dx_;
  std::vector<ConvScratch<T>> scratch_;
  std::vector<GradShare<T>> grad_shares_;
  Precision precision_ = Precision::fp32;
  Layout in_layout_ = Layout::nchw, out_layout_ = Layout::nchw;
  std::vector<std::unique_ptr<DnnlConv>> dnnl_;  // one per input shape met
};

}  // namespace hernav::nn
