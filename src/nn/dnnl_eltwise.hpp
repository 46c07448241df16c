// The element-wise passes of the oneDNN path over its activations (nn/nhwc.hpp; A = bfloat16 or
// float), each one oneDNN primitive (vectorised, threaded): what a convolution cannot fuse into
// its own output pass. Private to nn.
#pragma once
#include <optional>

#include "hernav/nn/nhwc.hpp"

namespace hernav::nn {

// y = LeakyReLU_slope(y + bias) + skip in place and in one pass, the LeakyReLU only with a slope
// and the sum only with a skip; bias is fp32, one per channel.
template <class A>
void add_bias_in_place(Nhwc<A>& y, const float* bias, std::optional<float> slope, const Nhwc<A>* skip);

// d = LeakyReLU'(·) ⊙ (d + add), in place: y is the LeakyReLU's output (its sign is its input's),
// d a gradient with respect to it; add (another such gradient) only when given.
template <class A>
void leaky_relu_backward(const Nhwc<A>& y, Nhwc<A>& d, float slope, const Nhwc<A>* add = nullptr);

// sums[c] += the sum of d over the batch and the pixels of channel c (fp32).
template <class A>
void add_channel_sums(const Nhwc<A>& d, float* sums);

}  // namespace hernav::nn
