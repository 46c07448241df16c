// Element-wise activations, applied in place: forward overwrites x with f(x), backward turns
// dL/dy into dL/dx in place using the forward's output (its sign is the input's sign).
#pragma once
#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

template <class T>
struct LeakyRelu {
  T slope = T(0.01);
  void forward(Tensor<T>& x) const;
  void backward(const Tensor<T>& y, Tensor<T>& dy) const;
};

template <class T>
struct Relu {
  void forward(Tensor<T>& x) const;
  void backward(const Tensor<T>& y, Tensor<T>& dy) const;
};

}  // namespace hernav::nn
