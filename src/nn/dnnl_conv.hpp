// A 3x3 convolution or transposed convolution (padding 1; stride 1 or 2, a transposed one of
// stride 2 with output_padding 1) run by oneDNN's primitives for one input shape. The tensors at
// the interface stay fp32, NCHW or NHWC, with torch's weight layouts; inside, the operands are
// converted into the layouts the primitives choose, as bf16 (fp32 accumulation, fp32 outputs and
// gradients). Private to nn: conv.cpp's layers hold one per input shape.
#pragma once
#include <oneapi/dnnl/dnnl.hpp>

#include <vector>

#include "hernav/nn/conv.hpp"
#include "hernav/nn/precision.hpp"

namespace hernav::nn {

// The CPU engine and stream every oneDNN primitive of the process runs on.
dnnl::engine& dnnl_engine();
dnnl::stream& dnnl_stream();

class DnnlConv {
 public:
  enum class Kind { conv, deconv };
  // x arrives and dL/dx leaves in `in`'s order, y is written and dL/dy arrives in `out`'s.
  DnnlConv(Kind kind, int batch, int in_channels, int out_channels, int in_height, int in_width, int stride,
           Precision precision, Layout in, Layout out);

  bool fits(int batch, int in_height, int in_width) const {
    return batch == batch_ && in_height == in_height_ && in_width == in_width_;
  }
  // y = conv(x, weights) + bias. Keeps the reordered x for backward_weights.
  void forward(const float* x, const float* weights, const float* bias, float* y);
  // From dy = dL/dy: dx = dL/dx (skipped when dx is null, as for a network's first layer), and
  // dL/dweights (torch layout) and dL/dbias added to the gradient buffers, from forward's input.
  void backward(const float* dy, const float* weights, float* dx, float* weight_grad, float* bias_grad);

 private:
  // A reorder between a user buffer (fp32, plain layout) and a primitive's memory, or nothing
  // when the primitive takes the user layout and type as they are.
  struct Move {
    dnnl::memory user, inner;
    dnnl::reorder reorder;
    bool needed = false;
  };
  static Move into(const dnnl::memory::desc& user, const dnnl::memory::desc& inner);
  static Move out_of(const dnnl::memory::desc& inner, const dnnl::memory::desc& user, bool accumulate = false);
  static void run_in(Move& m, const float* data);
  static void run_out(Move& m, float* data);

  // y += bias and dL/dbias += Σ dL/dy per channel, for the transposed kind (whose primitive,
  // a convolution's backward data, has no bias).
  void add_bias(const float* bias, float* y) const;
  void add_bias_grad(const float* dy, float* bias_grad) const;

  Kind kind_;
  int batch_, in_height_, in_width_, out_channels_ = 0;
  Layout out_layout_;
  long out_plane_ = 0;  // pixels per output channel
  dnnl::primitive forward_, backward_data_, backward_weights_;
  Move src_, weights_, dst_;                // forward: x, weights, y
  Move diff_dst_, data_weights_, diff_src_;  // backward data: dL/dy, weights, dL/dx
  // Backward weights' x and dL/dy, in their own layouts only where forward's and backward
  // data's differ; dL/dweights is added into the user's gradient buffer.
  Move x_for_weights_, dy_for_weights_, diff_weights_;
  bool x_reused_ = false, dy_reused_ = false;
  dnnl::memory bias_, diff_bias_;
};

}  // namespace hernav::nn
