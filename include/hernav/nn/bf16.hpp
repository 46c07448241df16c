// bfloat16 values for the bf16 path's products (nn/precision.hpp): the rounding, and a reusable
// rounded copy. The autoencoder's activations between layers are nn/nhwc.hpp's.
#pragma once
#include <Eigen/Core>

#include <vector>

#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

using bfloat16 = Eigen::bfloat16;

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

}  // namespace hernav::nn
