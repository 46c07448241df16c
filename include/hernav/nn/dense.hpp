// Fully connected layer y = W x + b over the last dimension: an input of shape (..., in) gives
// (..., out), every leading position one column of a single GEMM (Eigen threads it).
// Weight (out x in) is stored column-major. Keeps a pointer to its forward input for backward.
#pragma once
#include <string>

#include "hernav/core/rng.hpp"
#include "hernav/nn/bf16.hpp"
#include "hernav/nn/params.hpp"
#include "hernav/nn/precision.hpp"
#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

template <class T>
class Dense {
 public:
  Dense(Params<T>& params, const std::string& name, int in_features, int out_features);
  void init(Rng& rng);
  // fp32 (Eigen, the default) or bf16 products (float layers only; nn/gemm_bf16.hpp). Inputs,
  // outputs and gradients stay fp32 either way.
  void set_precision(Precision precision);

  // Any input whose size is a multiple of in_features; rank-4 images are flattened to (N, C*H*W).
  Tensor<T>& forward(const Tensor<T>& x);
  Tensor<T>& backward(const Tensor<T>& dy);
  double forward_flops(std::size_t rows) const { return 2.0 * static_cast<double>(rows) * in_ * out_; }

  const Tensor<T>& forward_output() const { return y_; }  // as changed in place by an activation
  int in_features() const { return in_; }
  int out_features() const { return out_; }
  bool need_input_grad = true;

 private:
  Params<T>& params_;
  int in_, out_;
  ParamView weight_, bias_;
  const Tensor<T>* input_ = nullptr;
  Tensor<T> y_, dx_;
  bool bf16_ = false, forward_bf16_ = false;  // backward follows the last forward's precision
  Bf16Copy weight16_, x16_, dy16_;  // bf16: the operands, the weight's and x's from forward
};

}  // namespace hernav::nn
