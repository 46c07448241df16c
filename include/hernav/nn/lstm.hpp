// LSTM layer (torch's gate order i, f, g, o; one bias) over a batch of sequences (T, B, input),
// with back-propagation through time that starts from a given (h0, c0) and returns its gradient
// (for stored-state and burn-in replay). The input projection of all T steps is one GEMM; each
// step adds one (4H x H)(H x B) GEMM for the recurrence.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/nn/bf16.hpp"
#include "hernav/nn/gemm_bf16.hpp"
#include "hernav/nn/params.hpp"
#include "hernav/nn/precision.hpp"
#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

template <class T>
class Lstm {
 public:
  Lstm(Params<T>& params, const std::string& name, int input_size, int hidden_size);
  // Weights truncated normal with std sqrt(1 / fan_in) (tanh/sigmoid units, not ReLU: He's factor 2
  // would saturate the gates); biases zero except the forget gate's, 1, so memory starts open.
  void init(Rng& rng);
  // fp32 (Eigen, the default) or bf16 products (float layers only; nn/gemm_bf16.hpp); the
  // gates, states and gradients stay fp32 either way.
  void set_precision(Precision precision);

  // x: (T, B, input); h0, c0: (B, hidden), or nullptr for zeros. Returns every step's h: (T, B, hidden).
  Tensor<T>& forward(const Tensor<T>& x, const Tensor<T>* h0 = nullptr, const Tensor<T>* c0 = nullptr);
  // dh: gradients of the outputs, (T, B, hidden). Back-propagates through the first `steps` steps
  // only (all when steps < 0): later outputs must have no gradient, as the next-state half of a
  // double-Q batch. Adds to the parameter gradients; returns dL/dx for those steps (steps, B, input).
  Tensor<T>& backward(const Tensor<T>& dh, int steps = -1);
  const Tensor<T>& grad_h0() const { return dh0_; }  // (B, hidden), after backward
  const Tensor<T>& grad_c0() const { return dc0_; }
  // The state after the last step of the forward pass, to continue a sequence.
  const Tensor<T>& final_h() const { return h_last_; }
  const Tensor<T>& final_c() const { return c_last_; }

  double forward_flops(int steps, int batch) const;
  int input_size() const { return in_; }
  int hidden_size() const { return hidden_; }
  bool need_input_grad = true;

 private:
  Params<T>& params_;
  int in_, hidden_;
  ParamView w_ih_, w_hh_, bias_;
  const Tensor<T>* input_ = nullptr;
  Tensor<T> gates_;  // (T, B, 4H) after their nonlinearities
  Tensor<T> c_, tanh_c_, h_;  // (T, B, H)
  Tensor<T> h0_, c0_, h_last_, c_last_;
  Tensor<T> d_gates_, dx_, dh0_, dc0_, dh_next_, dc_, d_h_;
  // bf16: x, every step's input state (h0, h_0 .. h_{T-2}) and the gate gradients rounded, and
  // the products with the weights packed (once per pass), one per batch shape met: W_ih x,
  // W_hh h, W_hh^T dgates and W_ih^T dgates.
  bool bf16_ = false, forward_bf16_ = false;  // backward follows the last forward's precision
  Bf16Copy x16_;
  std::vector<bfloat16, Eigen::aligned_allocator<bfloat16>> h16_, dg16_;
  std::vector<std::unique_ptr<Bf16Product>> projection_, recurrence_, recurrence_back_, projection_back_;
  Bf16Product* step_product_ = nullptr;  // this forward pass's W_hh h
};

}  // namespace hernav::nn
