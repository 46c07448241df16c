#include "hernav/nn/optim.hpp"

#include <algorithm>
#include <cmath>

#include "hernav/core/error.hpp"

namespace hernav::nn {

template <class T>
Adam<T>::Adam(std::size_t size, AdamConfig config) : config_(config), m_(size, T(0)), v_(size, T(0)) {}

template <class T>
void Adam<T>::step(std::span<T> params, std::span<const T> grads) {
  if (params.size() != m_.size() || grads.size() != m_.size())
    fail("adam: optimiser for ", m_.size(), " parameters given ", params.size(), " parameters and ", grads.size(),
         " gradients");
  ++t_;
  const double c1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
  const double c2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
  const T b1 = static_cast<T>(config_.beta1), b2 = static_cast<T>(config_.beta2);
  const T step = static_cast<T>(config_.learning_rate / c1), inv_c2 = static_cast<T>(1.0 / std::sqrt(c2));
  const T eps = static_cast<T>(config_.epsilon);
  T* p = params.data();
  const T* g = grads.data();
  T* m = m_.data();
  T* v = v_.data();
  const long n = static_cast<long>(m_.size());
#pragma omp parallel for simd schedule(static) if (n > 1 << 16)
  for (long i = 0; i < n; ++i) {
    m[i] = b1 * m[i] + (T(1) - b1) * g[i];
    v[i] = b2 * v[i] + (T(1) - b2) * g[i] * g[i];
    p[i] -= step * m[i] / (std::sqrt(v[i]) * inv_c2 + eps);
  }
}

template <class T>
void clip_by_value(std::span<T> grads, T limit) {
  for (T& g : grads) g = std::clamp(g, -limit, limit);
}

template <class T>
double clip_by_global_norm(std::span<T> grads, double max_norm) {
  double sum = 0.0;
  for (const T g : grads) sum += static_cast<double>(g) * static_cast<double>(g);
  const double norm = std::sqrt(sum);
  if (norm > max_norm && norm > 0.0) {
    const T scale = static_cast<T>(max_norm / norm);
    for (T& g : grads) g *= scale;
  }
  return norm;
}

template <class T>
void polyak_update(std::span<T> target, std::span<const T> online, double tau) {
  if (target.size() != online.size()) fail("polyak: networks differ in size");
  const T a = static_cast<T>(tau), keep = static_cast<T>(1.0 - tau);
  for (std::size_t i = 0; i < target.size(); ++i) target[i] = keep * target[i] + a * online[i];
}

template class Adam<float>;
template class Adam<double>;
template void clip_by_value(std::span<float>, float);
template void clip_by_value(std::span<double>, double);
template double clip_by_global_norm(std::span<float>, double);
template double clip_by_global_norm(std::span<double>, double);
template void polyak_update(std::span<float>, std::span<const float>, double);
template void polyak_update(std::span<double>, std::span<const double>, double);

}  // namespace hernav::nn
