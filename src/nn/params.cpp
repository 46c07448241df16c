#include "hernav/nn/params.hpp"

#include <algorithm>
#include <cmath>

#include "hernav/nn/chunks.hpp"

namespace hernav::nn {

template <class T>
ParamView Params<T>::add(const std::string& name, const Shape& shape) {
  for (const auto& t : tensors_)
    if (t.name == name) fail("network: parameter '", name, "' registered twice");
  ParamView view{values_.size(), shape.size()};
  tensors_.push_back({name, shape, view.offset, view.size});
  values_.resize(values_.size() + view.size, T(0));
  grads_.resize(values_.size(), T(0));
  return view;
}

template <class T>
void Params<T>::zero_grad() {
  // Memory-bound: on two threads for large models, as Adam's pass.
  for_each_chunk(static_cast<long>(grads_.size()), 1 << 20,
                 [&](long lo, long len) { std::fill_n(grads_.begin() + lo, len, T(0)); });
}

template <class T>
void Params<T>::copy_values_from(const Params& other) {
  if (other.values_.size() != values_.size() || other.tensors_.size() != tensors_.size())
    fail("network: cannot copy parameters between networks of different layouts");
  std::copy(other.values_.begin(), other.values_.end(), values_.begin());
}

template <class T>
void init_truncated_normal(std::span<T> values, double stddev, Rng& rng) {
  for (T& x : values) {
    double z;
    do z = rng.normal(); while (std::abs(z) > 2.0);
    x = static_cast<T>(z * stddev);
  }
}

template <class T>
void init_he_normal(std::span<T> values, int fan_in, Rng& rng) {
  init_truncated_normal(values, std::sqrt(2.0 / std::max(fan_in, 1)), rng);
}

template class Params<float>;
template class Params<double>;
template void init_truncated_normal(std::span<float>, double, Rng&);
template void init_truncated_normal(std::span<double>, double, Rng&);
template void init_he_normal(std::span<float>, int, Rng&);
template void init_he_normal(std::span<double>, int, Rng&);

}  // namespace hernav::nn
