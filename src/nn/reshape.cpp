#include "hernav/nn/reshape.hpp"

#include <algorithm>

namespace hernav::nn {
namespace {

Shape batched(int n, const Shape& sample) {
  switch (sample.rank()) {
    case 1: return {n, sample[0]};
    case 2: return {n, sample[0], sample[1]};
    case 3: return {n, sample[0], sample[1], sample[2]};
    default: fail("reshape: a sample needs 1 to 3 dimensions, got ", sample.str());
  }
}

}  // namespace

template <class T>
Tensor<T>& Reshape<T>::forward(const Tensor<T>& x) {
  const Shape out = batched(x.shape().rank() ? x.dim(0) : 0, sample_);
  if (out.size() != x.size()) fail("reshape: cannot reshape ", x.shape().str(), " to ", out.str());
  input_shape_ = x.shape();
  y_.resize(out);
  std::copy_n(x.data(), x.size(), y_.data());
  return y_;
}

template <class T>
Tensor<T>& Reshape<T>::backward(const Tensor<T>& dy) {
  if (dy.shape() != y_.shape()) fail("reshape: gradient shape ", dy.shape().str(), " != output ", y_.shape().str());
  dx_.resize(input_shape_);
  std::copy_n(dy.data(), dy.size(), dx_.data());
  return dx_;
}

template class Reshape<float>;
template class Reshape<double>;

}  // namespace hernav::nn
