// Optimiser and gradient transforms, all over one network's flat parameter / gradient buffers.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace hernav::nn {

struct AdamConfig {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

// Adam with bias correction, exactly torch.optim.Adam (no weight decay):
//   m = b1 m + (1 - b1) g;  v = b2 v + (1 - b2) g^2
//   p -= lr * (m / (1 - b1^t)) / (sqrt(v / (1 - b2^t)) + eps)
template <class T>
class Adam {
 public:
  Adam(std::size_t size, AdamConfig config = {});
  void step(std::span<T> params, std::span<const T> grads);

  const AdamConfig& config() const { return config_; }
  void set_learning_rate(double lr) { config_.learning_rate = lr; }
  // State, for checkpoints.
  std::int64_t steps() const { return t_; }
  void set_steps(std::int64_t t) { t_ = t; }
  std::span<T> first_moment() { return m_; }
  std::span<T> second_moment() { return v_; }

 private:
  AdamConfig config_;
  std::int64_t t_ = 0;
  std::vector<T, Eigen::aligned_allocator<T>> m_, v_;
};

// Clamps every gradient to [-limit, limit] (the thesis clips to [-1, 1]).
template <class T>
void clip_by_value(std::span<T> grads, T limit);

// Scales the gradients so their L2 norm is at most max_norm; returns the norm before clipping.
template <class T>
double clip_by_global_norm(std::span<T> grads, double max_norm);

// target = (1 - tau) target + tau online.
template <class T>
void polyak_update(std::span<T> target, std::span<const T> online, double tau);

}  // namespace hernav::nn
