// The activations of the bf16 path (nn/precision.hpp). A Tensor<bfloat16> has the logical shape
// (N, C, H, W) of its fp32 twin but stores its elements in NHWC order, the order oneDNN's AMX
// convolutions read and write, so they pass from layer to layer with no conversion. The layers'
// bf16 overloads take and give such tensors; a network converts at its boundaries (images, the
// dense layers, the loss) with the two functions below.
#pragma once
#include <Eigen/Core>

#include <vector>

#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

using bfloat16 = Eigen::bfloat16;

// fp32 (N, C, H, W) in NCHW order to bf16 in NHWC order (rounded to nearest even), and back.
void to_bf16(const Tensor<float>& nchw, Tensor<bfloat16>& nhwc);
void to_fp32(const Tensor<bfloat16>& nhwc, Tensor<float>& nchw);
// n values rounded to bf16 (nearest even), in the same order: the operands of a bf16 product.
void round_to_bf16(const float* from, bfloat16* to, std::size_t n);

// A bf16 copy of fp32 values, remade on request: a layer's weights once per pass, its
// activations once per product.
class Bf16Copy {
 public:
  const bfloat16* of(const float* from, std::size_t n) {
    if (values_.size() < n) values_.resize(n);
    round_to_bf16(from, values_.data(), n);
    return values_.data();
  }
  const bfloat16* data() const { return values_.data(); }

 private:
  std::vector<bfloat16, Eigen::aligned_allocator<bfloat16>> values_;
};

// The bf16 gradients in flight during a backward pass, shared by all of a network's layers: a
// residual block needs three at once (its output gradient, and two of its layers'), so three
// buffers, each as large as the largest gradient, serve the whole network in place of one per
// layer (at 256x256 that is 200 MB instead of about 500).
class GradientBuffers {
 public:
  // A buffer that holds neither of these gradients (either may be null or not one of ours).
  Tensor<bfloat16>& spare(const Tensor<bfloat16>* busy, const Tensor<bfloat16>* also_busy = nullptr);

 private:
  Tensor<bfloat16> buffers_[3];
};

}  // namespace hernav::nn
