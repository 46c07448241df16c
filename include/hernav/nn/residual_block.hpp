// The residual block of thesis section 3.2.1 (torch_reference.py's Block): three 3x3 layers,
//   a = LeakyReLU(c1(x))   (c1 carries the block's stride)
//   y = a + c3(LeakyReLU(c2(a)))
// with no activation after the sum. `Layer` is Conv2d (encoder) or ConvTranspose2d (decoder).
#pragma once
#include <string>

#include "hernav/nn/activation.hpp"
#include "hernav/nn/conv.hpp"

namespace hernav::nn {

template <class T, template <class> class Layer>
class ResidualBlock {
 public:
  ResidualBlock(Params<T>& params, const std::string& name, int in_channels, int out_channels, int stride);
  void init(Rng& rng);

  Shape output_shape(const Shape& input) const;
  Tensor<T>& forward(const Tensor<T>& x);
  Tensor<T>& backward(const Tensor<T>& dy);
  // The same on oneDNN in bf16 or fp32 (float blocks only; nn/nhwc.hpp), the LeakyReLUs and the
  // sum fused into the layers' passes where oneDNN can; the gradients live in the network's
  // shared buffers (dy may be one of them), dL/dx in one that is returned.
  Nhwc<bfloat16>& forward(const Nhwc<bfloat16>& x);
  Nhwc<float>& forward(const Nhwc<float>& x);
  Nhwc<bfloat16>& backward(const Nhwc<bfloat16>& dy, GradientBuffers<bfloat16>& buffers);
  Nhwc<float>& backward(const Nhwc<float>& dy, GradientBuffers<float>& buffers);
  double forward_flops(const Shape& input) const;

  // False for a network's first block: skips dL/dx of its first layer.
  void set_need_input_grad(bool need) { c1_.need_input_grad = need; }

 private:
  template <class A>
  Nhwc<A>& dnnl_forward(const Nhwc<A>& x);
  template <class A>
  Nhwc<A>& dnnl_backward(const Nhwc<A>& dy, GradientBuffers<A>& buffers);
  Layer<T> c1_, c2_, c3_;
  LeakyRelu<T> act_;
};

template <class T>
using EncoderBlock = ResidualBlock<T, Conv2d>;
template <class T>
using DecoderBlock = ResidualBlock<T, ConvTranspose2d>;

}  // namespace hernav::nn
