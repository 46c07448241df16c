#include "hernav/rl/drqn_network.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "hernav/nn/loss.hpp"

namespace hernav::rl {
namespace {

nn::LossKind nn_loss(LossKind kind) { return kind == LossKind::huber ? nn::LossKind::huber : nn::LossKind::mse; }

}  // namespace

DrqnNetwork::DrqnNetwork(const NetworkConfig& config, std::uint64_t seed)
    : config_(config),
      lstm_(params_, "lstm", config.input_size(), config.lstm_units),
      fc_(params_, "fc", config.lstm_units, config.fc_units),
      out_(params_, "out", config.fc_units, config.actions) {
  lstm_.need_input_grad = false;  // the inputs (codes, poses) are data, not trained here
  Rng rng(seed);
  lstm_.init(rng);
  fc_.init(rng);
  out_.init(rng);
}

void DrqnNetwork::set_precision(nn::Precision precision) {
  lstm_.set_precision(precision);
  fc_.set_precision(precision);
  out_.set_precision(precision);
}

nn::Tensor<float>& DrqnNetwork::forward(const nn::Tensor<float>& x, const nn::Tensor<float>* h0,
                                        const nn::Tensor<float>* c0) {
  nn::Tensor<float>& h = lstm_.forward(x, h0, c0);
  nn::Tensor<float>& a = fc_.forward(h);
  relu_.forward(a);
  return out_.forward(a);
}

void DrqnNetwork::backward(const nn::Tensor<float>& dq, int steps) {
  nn::Tensor<float>& da = out_.backward(dq);
  relu_.backward(fc_.forward_output(), da);
  lstm_.backward(fc_.backward(da), steps);
}

double DrqnNetwork::forward_flops(int steps, int batch) const {
  const double rows = static_cast<double>(steps) * batch;
  return lstm_.forward_flops(steps, batch) +
         2.0 * rows * (config_.lstm_units * config_.fc_units + config_.fc_units * config_.actions);
}

double DrqnNetwork::backward_flops(int steps, int batch) const {
  const double rows = static_cast<double>(steps) * batch, g = 4.0 * config_.lstm_units;
  double lstm = 2.0 * rows * g * (config_.input_size() + 2.0 * config_.lstm_units);  // weight grads + dh
  if (lstm_.need_input_grad) lstm += 2.0 * rows * g * config_.input_size();
  return lstm + 4.0 * rows * (config_.lstm_units * config_.fc_units + config_.fc_units * config_.actions);
}

SequenceBatch random_sequence_batch(const NetworkConfig& network, int tau, int batch, std::uint64_t seed) {
  SequenceBatch seq;
  seq.inputs.resize({tau + 1, batch, network.input_size()});
  Rng rng(seed);
  for (std::size_t i = 0; i < seq.inputs.size(); ++i) seq.inputs[i] = static_cast<float>(rng.normal());
  const std::size_t n = static_cast<std::size_t>(tau) * static_cast<std::size_t>(batch);
  for (std::size_t i = 0; i < n; ++i) {
    seq.actions.push_back(static_cast<int>(rng.below(static_cast<std::uint64_t>(network.actions))));
    seq.rewards.push_back(static_cast<float>(rng.normal()));
    seq.dones.push_back(0.0f);
    seq.mask.push_back(1.0f);
  }
  return seq;
}

void q_targets(std::span<const float> q_online_next, std::span<const float> q_target_next, int actions,
               std::span<const float> rewards, std::span<const float> dones, std::span<const float> mask,
               int columns, double gamma, TargetRule rule, int n_step, std::span<float> out) {
  const std::size_t n = rewards.size(), a = static_cast<std::size_t>(actions);
  if (q_online_next.size() != n * a || q_target_next.size() != n * a || dones.size() != n || mask.size() != n ||
      out.size() != n)
    fail("q_targets: Q rows, rewards, dones, mask and output differ in size");
  if (columns < 1 || n % static_cast<std::size_t>(columns) != 0 || n_step < 1)
    fail("q_targets: ", n, " entries do not make whole steps of ", columns, " columns, or n_step ", n_step, " < 1");
  // The one-step target of every i first: an n-step sum ends in the one of its last step.
  for (std::size_t i = 0; i < n; ++i) {
    const float* chooser = (rule == TargetRule::double_q ? q_online_next : q_target_next).data() + i * a;
    const std::size_t best = static_cast<std::size_t>(std::max_element(chooser, chooser + a) - chooser);
    const double bootstrap = q_target_next[i * a + best];
    out[i] = static_cast<float>(rewards[i] + gamma * (1.0 - dones[i]) * bootstrap);
  }
  if (n_step == 1) return;
  // In place, forward: y_t reads only the one-step targets of steps t and later, still untouched.
  const std::size_t cols = static_cast<std::size_t>(columns), steps = n / cols;
  for (std::size_t b = 0; b < cols; ++b)
    for (std::size_t t = 0; t < steps; ++t) {
      double sum = 0, discount = 1;
      for (std::size_t j = t;; ++j) {
        const std::size_t i = j * cols + b;
        const bool last = j + 1 == steps || j + 1 - t == static_cast<std::size_t>(n_step) || dones[i] > 0 ||
                          mask[i + cols] == 0;
        if (last) {
          sum += discount * out[i];  // the last step summed brings its own one-step target
          break;
        }
        sum += discount * rewards[i];
        discount *= gamma;
      }
      out[t * cols + b] = static_cast<float>(sum);
    }
}

DoubleQLearner::DoubleQLearner(const NetworkConfig& network, const UpdateConfig& update, std::uint64_t seed)
    : config_(update),
      online_(network, seed),
      target_(network, seed),
      adam_(online_.params().size(), nn::AdamConfig{update.learning_rate, 0.9, 0.999, 1e-8}) {}

UpdateStats DoubleQLearner::update(const SequenceBatch& batch) {
  const int tau = batch.steps(), b = batch.batch(), na = online_.config().actions;
  const std::size_t n = static_cast<std::size_t>(tau) * b;
  if (tau < 1 || batch.inputs.dim(2) != online_.config().input_size())
    fail("drqn update: expected inputs [tau + 1, B, ", online_.config().input_size(), "], got ",
         batch.inputs.shape().str());
  if (batch.actions.size() != n || batch.rewards.size() != n || batch.dones.size() != n || batch.mask.size() != n)
    fail("drqn update: actions, rewards, dones and mask need tau * B = ", n, " entries");
  const nn::Tensor<float>* h0 = batch.h0.size() ? &batch.h0 : nullptr;
  const nn::Tensor<float>* c0 = batch.c0.size() ? &batch.c0 : nullptr;

  // The two forward passes are independent: on two threads each runs serially, which beats
  // splitting every one of their small per-step GEMMs (in bf16 too: the matmuls there keep
  // scratch memory of their own, nn/gemm_bf16.cpp).
  const nn::Tensor<float>* q_ptr = nullptr;
  const nn::Tensor<float>* qt_ptr = nullptr;
#pragma omp parallel sections num_threads(2) if (omp_get_max_threads() > 1)
  {
#pragma omp section
    qt_ptr = &target_.forward(batch.inputs, h0, c0);
#pragma omp section
    q_ptr = &online_.forward(batch.inputs, h0, c0);
  }
  const nn::Tensor<float>& q = *q_ptr;
  const nn::Tensor<float>& qt = *qt_ptr;
  const std::size_t next = static_cast<std::size_t>(b) * na;  // offset of step 1
  y_.resize(n), taken_.resize(n), grad_.resize(n);
  q_targets(std::span<const float>(q.data() + next, n * na), std::span<const float>(qt.data() + next, n * na), na,
            batch.rewards, batch.dones, batch.mask, b, config_.gamma, config_.target, config_.n_step, y_);
  double q_sum = 0, mask_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int a = batch.actions[i];
    if (a < 0 || a >= na) fail("drqn update: action ", a, " outside [0, ", na, ")");
    taken_[i] = q[i * na + static_cast<std::size_t>(a)];
    q_sum += batch.mask[i] * taken_[i];
    mask_sum += batch.mask[i];
  }
  UpdateStats stats;
  stats.loss = nn::regression_loss<float>(nn_loss(config_.loss), taken_, y_, batch.mask, grad_,
                                          config_.huber_delta);
  stats.mean_q = mask_sum > 0 ? q_sum / mask_sum : 0.0;

  dq_.resize(q.shape());
  dq_.zero();
  for (std::size_t i = 0; i < n; ++i) dq_[i * na + static_cast<std::size_t>(batch.actions[i])] = grad_[i];
  auto& params = online_.params();
  params.zero_grad();
  online_.backward(dq_, tau);
  if (gradient_hook_) gradient_hook_(params.grads());
  if (config_.clip_value > 0) nn::clip_by_value(params.grads(), static_cast<float>(config_.clip_value));
  stats.grad_norm = config_.clip_norm > 0 ? nn::clip_by_global_norm(params.grads(), config_.clip_norm) : 0.0;
  adam_.step(params.values(), params.grads());
  ++updates_;
  if (config_.target_update == TargetUpdate::copy) {
    if (updates_ % config_.copy_every == 0) target_.params().copy_values_from(params);
  } else {
    nn::polyak_update(target_.params().values(), std::span<const float>(params.values()), config_.polyak);
  }
  stats.flops = 2 * online_.forward_flops(tau + 1, b) + online_.backward_flops(tau, b);
  return stats;
}

}  // namespace hernav::rl
