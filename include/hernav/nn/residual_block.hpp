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
  double forward_flops(const Shape& input) const;

  // False for a network's first block: skips dL/dx of its first layer.
  void set_need_input_grad(bool need) { c1_.need_input_grad = need; }
  // The layers' precision; with bf16, x arrives in `in`'s order and every layer writes `out`'s
  // (the residual sum adds c1's output to c3's, so both keep one order).
  void set_precision(Precision precision, Layout in = Layout::nchw, Layout out = Layout::nchw) {
    c1_.set_precision(precision, in, out);
    c2_.set_precision(precision, out, out);
    c3_.set_precision(precision, out, out);
  }

 private:
  Layer<T> c1_, c2_, c3_;
  LeakyRelu<T> act_;
};

template <class T>
using EncoderBlock = ResidualBlock<T, Conv2d>;
template <class T>
using DecoderBlock = ResidualBlock<T, ConvTranspose2d>;

}  // namespace hernav::nn
