// Gives each sample of a batch a new shape (flatten, or a vector back into an image), copying:
// it is used only on small bottleneck tensors, and a copy keeps every layer owning its output.
#pragma once
#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

template <class T>
class Reshape {
 public:
  // `sample` is the new per-sample shape; the batch (first) dimension is kept.
  explicit Reshape(Shape sample) : sample_(sample) {}

  Tensor<T>& forward(const Tensor<T>& x);
  Tensor<T>& backward(const Tensor<T>& dy);

 private:
  Shape sample_, input_shape_;
  Tensor<T> y_, dx_;
};

}  // namespace hernav::nn
