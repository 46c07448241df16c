// 3x3 convolutions with padding 1, lowered to Eigen GEMMs by im2col in L2-sized tiles (row tiles
// of large images, groups of small images stacked into one GEMM), OpenMP over the batch.
// Conv2d has torch's weight layout (out, in, 3, 3); ConvTranspose2d has torch's (in, out, 3, 3)
// and, for stride 2, output_padding 1, so it doubles the size exactly (8 -> 16).
// Both cache a pointer to their forward input: keep it alive until backward. Float layers also
// run on oneDNN, in bf16 or fp32 (nn/precision.hpp), when given NHWC activations (nn/nhwc.hpp).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/nn/im2col.hpp"
#include "hernav/nn/nhwc.hpp"
#include "hernav/nn/params.hpp"
#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

template <class A>
class DnnlConv;  // src/nn/dnnl_conv.hpp

// What a layer on oneDNN applies to conv(x) + bias in the same pass, in this order: a LeakyReLU
// (with a slope), then the sum with a residual input (with a skip, of the output's shape).
template <class A>
struct Epilogue {
  std::optional<float> leaky_slope;
  const Nhwc<A>* skip = nullptr;
};

// What both layer kinds keep for oneDNN in one element type and the passes they share
// (conv.cpp): the input and output, and oneDNN's primitives, one per input shape (and epilogue)
// met, the last forward's for backward.
template <class A>
struct DnnlPass {
  DnnlPass();
  ~DnnlPass();
  const Nhwc<A>* input = nullptr;
  Nhwc<A> y;
  std::vector<std::unique_ptr<DnnlConv<A>>> made;
  DnnlConv<A>* last = nullptr;

  // y (of shape `out`) = epilogue(conv(x) + bias), of a convolution or a transposed one.
  Nhwc<A>& forward(bool transposed, const Nhwc<A>& x, const Shape& out, int stride, const Epilogue<A>& epilogue,
                   const float* weight, const float* bias);
  // dx (empty unless need_input_grad), and the parameter gradients added to.
  void backward(const char* layer, const Nhwc<A>& dz, Nhwc<A>& dx, bool need_input_grad, float* weight_grad,
                float* bias_grad);
};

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

  Shape output_shape(const Shape& input) const;
  Tensor<T>& forward(const Tensor<T>& x);
  // Adds dL/dweight and dL/dbias to the gradient buffer; returns dL/dx (empty when
  // need_input_grad is false, as for a network's first layer).
  Tensor<T>& backward(const Tensor<T>& dy);
  // On oneDNN in bf16 or fp32 (float layers only): returns epilogue(conv(x) + bias). Its
  // backward takes dz = dL/d(conv(x) + bias), the epilogue's derivative already applied by the
  // caller, and writes dL/dx into dx (left empty when need_input_grad is false).
  Nhwc<bfloat16>& forward(const Nhwc<bfloat16>& x, const Epilogue<bfloat16>& epilogue = {});
  Nhwc<float>& forward(const Nhwc<float>& x, const Epilogue<float>& epilogue = {});
  void backward(const Nhwc<bfloat16>& dz, Nhwc<bfloat16>& dx);
  void backward(const Nhwc<float>& dz, Nhwc<float>& dx);
  double forward_flops(const Shape& input) const;  // multiply-adds x 2
  const Tensor<T>& forward_output() const { return y_; }  // as changed in place by an activation
  template <class A>  // the last oneDNN forward's output in A
  const Nhwc<A>& dnnl_output() const {
    if constexpr (std::is_same_v<A, bfloat16>) return bf16_.y;
    else return f32_.y;
  }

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
  DnnlPass<bfloat16> bf16_;
  DnnlPass<float> f32_;
};

template <class T>
class ConvTranspose2d {
 public:
  ConvTranspose2d(Params<T>& params, const std::string& name, int in_channels, int out_channels, int stride);
  ~ConvTranspose2d();
  void init(Rng& rng);

  Shape output_shape(const Shape& input) const;
  Tensor<T>& forward(const Tensor<T>& x);
  Tensor<T>& backward(const Tensor<T>& dy);
  // On oneDNN, as Conv2d's.
  Nhwc<bfloat16>& forward(const Nhwc<bfloat16>& x, const Epilogue<bfloat16>& epilogue = {});
  Nhwc<float>& forward(const Nhwc<float>& x, const Epilogue<float>& epilogue = {});
  void backward(const Nhwc<bfloat16>& dz, Nhwc<bfloat16>& dx);
  void backward(const Nhwc<float>& dz, Nhwc<float>& dx);
  double forward_flops(const Shape& input) const;
  const Tensor<T>& forward_output() const { return y_; }
  template <class A>
  const Nhwc<A>& dnnl_output() const {
    if constexpr (std::is_same_v<A, bfloat16>) return bf16_.y;
    else return f32_.y;
  }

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
  DnnlPass<bfloat16> bf16_;
  DnnlPass<float> f32_;
};

}  // namespace hernav::nn
