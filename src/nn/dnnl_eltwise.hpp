// The element-wise passes of the bf16 path over bf16 activations (nn/bf16.hpp), each one oneDNN
// primitive (vectorised, threaded): what a convolution cannot fuse into its own output pass.
// Private to nn.
#pragma once
#include <optional>

#include "hernav/nn/bf16.hpp"

namespace hernav::nn {

// y = LeakyReLU_slope(y + bias) + skip in place and in one pass, the LeakyReLU only with a slope
// and the sum only with a skip; bias is fp32, one per channel.
void add_bias_in_place(Tensor<bfloat16>& y, const float* bias, std::optional<float> slope,
                       const Tensor<bfloat16>* skip);

// d = LeakyReLU'(·) ⊙ (d + add), in place: y is the LeakyReLU's output (its sign is its input's),
// d a gradient with respect to it; add (another such gradient) only when given.
void leaky_relu_backward(const Tensor<bfloat16>& y, Tensor<bfloat16>& d, float slope,
                         const Tensor<bfloat16>* add = nullptr);

// sums[c] += the sum of d over the batch and the pixels of channel c (fp32).
void add_channel_sums(const Tensor<bfloat16>& d, float* sums);

}  // namespace hernav::nn
