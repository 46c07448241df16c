#include "hernav/nn/loss.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hernav::nn {

template <class T>
double regression_loss(LossKind kind, std::span<const T> p, std::span<const T> t, std::span<const T> mask,
                       std::span<T> grad, double delta) {
  const std::size_t n = p.size();
  if (t.size() != n || grad.size() != n || (!mask.empty() && mask.size() != n))
    fail("loss: predictions, targets, mask and gradient differ in size");
  double weight = 0.0;
  for (std::size_t i = 0; i < n; ++i) weight += mask.empty() ? 1.0 : static_cast<double>(mask[i]);
  const double scale = weight > 0.0 ? 1.0 / weight : 0.0;
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = mask.empty() ? 1.0 : static_cast<double>(mask[i]);
    const double d = static_cast<double>(p[i]) - static_cast<double>(t[i]);
    double l, g;
    if (kind == LossKind::mse) {
      l = d * d, g = 2.0 * d;
    } else if (std::abs(d) <= delta) {
      l = 0.5 * d * d, g = d;
    } else {
      l = delta * (std::abs(d) - 0.5 * delta), g = d > 0 ? delta : -delta;
    }
    total += m * l;
    grad[i] = static_cast<T>(m * g * scale);
  }
  return total * scale;
}

template <class T>
double mse_loss(const Tensor<T>& prediction, const Tensor<T>& target, Tensor<T>& grad) {
  if (prediction.shape() != target.shape())
    fail("loss: prediction ", prediction.shape().str(), " and target ", target.shape().str(), " differ");
  grad.resize(prediction.shape());
  const long n = static_cast<long>(prediction.size());
  const T* p = prediction.data();
  const T* t = target.data();
  T* g = grad.data();
  const T scale = T(2) / static_cast<T>(n);
  // Summed in fixed chunks, the chunks added in order: the same loss on any thread count. The
  // partial sums are kept between calls (a training step does not allocate).
  constexpr long kChunk = 1 << 16;
  const long chunks = (n + kChunk - 1) / kChunk;
  thread_local std::vector<double> kept;
  std::vector<double>& partial = kept;  // this thread's, shared with the workers below
  partial.assign(static_cast<std::size_t>(chunks), 0.0);
#pragma omp parallel for schedule(static) if (chunks > 1)
  for (long c = 0; c < chunks; ++c) {
    double sum = 0.0;
    const long hi = std::min(n, (c + 1) * kChunk);
#pragma omp simd reduction(+ : sum)
    for (long i = c * kChunk; i < hi; ++i) {
      const T d = p[i] - t[i];
      sum += static_cast<double>(d) * static_cast<double>(d);
      g[i] = scale * d;
    }
    partial[static_cast<std::size_t>(c)] = sum;
  }
  double total = 0.0;
  for (const double sum : partial) total += sum;
  return total / static_cast<double>(n);
}

template double regression_loss(LossKind, std::span<const float>, std::span<const float>, std::span<const float>,
                                std::span<float>, double);
template double regression_loss(LossKind, std::span<const double>, std::span<const double>,
                                std::span<const double>, std::span<double>, double);
template double mse_loss(const Tensor<float>&, const Tensor<float>&, Tensor<float>&);
template double mse_loss(const Tensor<double>&, const Tensor<double>&, Tensor<double>&);

}  // namespace hernav::nn
