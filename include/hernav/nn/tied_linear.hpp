// A linear autoencoder with tied weights, PCA's shape: the code z = W x + b_code of an input x
// (N, in), and the reconstruction W^T z + b_input of a code (N, out). One weight (out x in,
// column-major, as Dense's) serves both ways, so it holds half the parameters of two dense
// layers; its memory-bound work (Adam, rounding to bf16, clipping) is then half as large too.
// Both products are in fp32 (Eigen) or bf16 (float layers; nn/gemm_bf16.hpp), the weight rounded
// once per pass. Keeps pointers to its inputs for backward.
#pragma once
#include <string>

#include "hernav/nn/bf16.hpp"
#include "hernav/nn/params.hpp"
#include "hernav/nn/precision.hpp"
#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

template <class T>
class TiedLinear {
 public:
  // Parameters start at zero: what feeds this layer's inputs moves them first.
  TiedLinear(Params<T>& params, const std::string& name, int in_features, int out_features);
  void set_precision(Precision precision);

  // x: (N, in) or images (N, C, H, W) with C*H*W = in. Returns z, (N, out).
  Tensor<T>& encode(const Tensor<T>& x);
  // z: (N, out), after encode in the same pass. Returns the reconstruction, (N, in).
  Tensor<T>& decode(const Tensor<T>& z);
  // dL/dz from dL/d(reconstruction) (N, in), the decode's part of the code's gradient.
  Tensor<T>& code_gradient(const Tensor<T>& d_reconstruction);
  // Adds the weight and bias gradients of both products, given the code's whole gradient dz;
  // returns dL/dx (empty unless need_input_grad).
  Tensor<T>& backward(const Tensor<T>& dz);
  double forward_flops(std::size_t rows) const { return 4.0 * static_cast<double>(rows) * in_ * out_; }
  bool need_input_grad = false;

 private:
  Params<T>& params_;
  int in_, out_;
  ParamView weight_, code_bias_, input_bias_;
  const Tensor<T>* x_ = nullptr;
  const Tensor<T>* z_ = nullptr;
  const Tensor<T>* d_reconstruction_ = nullptr;
  Tensor<T> code_, reconstruction_, d_code_, dx_;
  // The weight's gradient is one product over both passes: [z | dz] (out x 2N) times
  // [dy | x]^T (2N x in), one pass over the weight's gradient instead of two.
  std::vector<T, Eigen::aligned_allocator<T>> codes_, inputs_;
  bool bf16_ = false, forward_bf16_ = false;
  Bf16Copy weight16_, x16_, z16_, dy16_;  // rounded once, reused by the weight gradient
  std::vector<bfloat16, Eigen::aligned_allocator<bfloat16>> codes16_, inputs16_;
};

}  // namespace hernav::nn
