// A 3x3 convolution or transposed convolution (padding 1; stride 1 or 2, a transposed one of
// stride 2 with output_padding 1) run by oneDNN's primitives for one input shape: activations
// and their gradients of type A (bfloat16 or float) in NHWC order (nn/nhwc.hpp), weights fp32 in
// torch's layouts (converted to A in the primitives' own layouts each pass), fp32 accumulation,
// fp32 weight and bias gradients. Private to nn: conv.cpp's layers hold one per input shape.
#pragma once
#include <oneapi/dnnl/dnnl.hpp>

#include <optional>
#include <vector>

#include "hernav/nn/conv.hpp"

namespace hernav::nn {

template <class A>
class DnnlConv {
 public:
  // conv: a convolution. deconv: a transposed convolution of stride 2, run as the convolution it
  // is the adjoint of. flipped: a transposed convolution of stride 1, which is the convolution
  // with each kernel turned by 180 degrees and in and out swapped, run as that (so the epilogue
  // rides on its output pass like a convolution's).
  enum class Kind { conv, deconv, flipped };
  DnnlConv(Kind kind, const Shape& input, int out_channels, int stride, const Epilogue<A>& epilogue);

  // Whether these primitives serve this input and this epilogue (which is built into them) at
  // the current thread count (which they keep from when they were made).
  bool fits(const Shape& input, const Epilogue<A>& epilogue) const;
  bool fits_shape(const Shape& input, const Epilogue<A>& epilogue) const;
  // y = epilogue(conv(x, weights) + bias); y already has the output shape. Keeps x's address
  // for backward_weights: x must live until backward.
  void forward(const Nhwc<A>& x, const float* weights, const float* bias, Nhwc<A>& y, const Nhwc<A>* skip);
  // From dz = dL/d(conv(x) + bias): dx = dL/dx (skipped when null, as for a network's first
  // layer) with forward's weights (the optimiser steps after backward), and dL/dweights (torch
  // layout) and dL/dbias added to the gradient buffers.
  void backward(const Nhwc<A>& dz, Nhwc<A>* dx, float* weight_grad, float* bias_grad);

 private:
  Kind kind_;
  Shape input_;
  int threads_;
  std::optional<float> slope_;  // the epilogue's (nn/conv.hpp), built into the primitives
  bool has_skip_ = false;
  dnnl::memory::desc small_, large_, user_weights_, bias_;
  dnnl::primitive forward_, backward_data_, backward_weights_;
  dnnl::memory::desc forward_scratch_, backward_data_scratch_, backward_weights_scratch_;  // their scratchpads' sizes
  // fp32 weights -> A in the forward's and the backward data's layouts; the weight gradient
  // out of backward weights' layout, added to the user's buffer.
  dnnl::memory weights_, data_weights_, diff_weights_, diff_bias_;
  dnnl::reorder to_weights_, to_data_weights_, add_weight_grad_;
  bool reorder_data_weights_ = false;
  dnnl::memory x_;  // forward's input, for backward weights
  // flipped: the turned kernels, and the weight gradient before it is turned back.
  std::vector<float> turned_, turned_grad_;
};

}  // namespace hernav::nn
