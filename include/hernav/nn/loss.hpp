// Regression losses: the mean over (masked) elements, and dL/dprediction.
#pragma once
#include <span>

#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

enum class LossKind { mse, huber };

// sum_i m_i l(p_i - t_i) / sum_i m_i with l(d) = d^2 (mse) or Huber with threshold `delta`
// (d^2 / 2 inside, delta (|d| - delta / 2) outside, torch's huber_loss). An empty mask counts every
// element; an all-zero mask gives loss 0 and zero gradients. `grad` receives dL/dp.
template <class T>
double regression_loss(LossKind kind, std::span<const T> prediction, std::span<const T> target,
                       std::span<const T> mask, std::span<T> grad, double delta = 1.0);

// Mean squared error over all elements of two tensors of one shape; resizes `grad` to match.
template <class T>
double mse_loss(const Tensor<T>& prediction, const Tensor<T>& target, Tensor<T>& grad);

}  // namespace hernav::nn
