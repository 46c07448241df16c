// The recurrent Q-network (thesis section 3.3): LSTM over the per-step input
// [latent code, position, goal, previous action one-hot] -> Dense + ReLU -> Dense to one Q per action,
// and the double-Q update on a batch of replayed sequences.
#pragma once
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "hernav/nn/activation.hpp"
#include "hernav/nn/dense.hpp"
#include "hernav/nn/lstm.hpp"
#include "hernav/nn/optim.hpp"
#include "hernav/rl/network_config.hpp"

namespace hernav::rl {

class DrqnNetwork {
 public:
  DrqnNetwork(const NetworkConfig& config, std::uint64_t seed);
  DrqnNetwork(const DrqnNetwork&) = delete;
  DrqnNetwork& operator=(const DrqnNetwork&) = delete;

  // x: (T, B, input_size); h0, c0: (B, lstm_units) or nullptr for zeros. Returns Q: (T, B, actions).
  nn::Tensor<float>& forward(const nn::Tensor<float>& x, const nn::Tensor<float>* h0 = nullptr,
                             const nn::Tensor<float>* c0 = nullptr);
  // dq: (T, B, actions). Back-propagates through the first `steps` steps (all when < 0).
  void backward(const nn::Tensor<float>& dq, int steps = -1);
  // The products' arithmetic (nn/precision.hpp; resolved): fp32 by default, or bf16.
  void set_precision(nn::Precision precision);

  const NetworkConfig& config() const { return config_; }
  nn::Params<float>& params() { return params_; }
  nn::Lstm<float>& lstm() { return lstm_; }
  double forward_flops(int steps, int batch) const;
  double backward_flops(int steps, int batch) const;

 private:
  NetworkConfig config_;
  nn::Params<float> params_;
  nn::Lstm<float> lstm_;
  nn::Dense<float> fc_, out_;
  nn::Relu<float> relu_;
};

// Replayed sequences for one update. The inputs hold tau + 1 steps, o_0 .. o_tau, so o'_t = o_{t+1}
// and one forward pass serves both Q(o_t) and Q(o'_t).
struct SequenceBatch {
  nn::Tensor<float> inputs;    // (tau + 1, B, input_size)
  std::vector<int> actions;    // tau * B, index t * B + b: the action taken at o_t
  std::vector<float> rewards;  // tau * B
  std::vector<float> dones;    // tau * B: 1 where o'_t is a true terminal (no bootstrap)
  std::vector<float> mask;     // tau * B: 0 on padding after an episode's end
  nn::Tensor<float> h0, c0;    // (B, lstm_units) stored initial state, or empty for zeros

  int steps() const { return inputs.shape().rank() == 3 ? inputs.dim(0) - 1 : 0; }
  int batch() const { return inputs.shape().rank() == 3 ? inputs.dim(1) : 0; }
};

// Random sequences of the given shape (inputs and rewards normal, random actions, no ends, all
// steps counted): what the benchmarks and tests time or exercise the update with.
SequenceBatch random_sequence_batch(const NetworkConfig& network, int tau, int batch, std::uint64_t seed);

// The TD targets of a time-major batch (i = t * columns + b, one Q row of `actions` per i, taken
// at o_{t+1}). With n_step = 1, y_i = r_i + gamma (1 - done_i) Q_target(o'_i, a*_i), where
// a*_i = argmax_a Q_online(o'_i, a) (double_q) or argmax_a Q_target(o'_i, a) (target_max).
// With n_step = n, y_t = r_t + gamma r_{t+1} + ... + gamma^(m-1) r_{t+m-1} + gamma^m (1 - done)
// Q_target at o_{t+m}: m is n, or fewer where the sequence ends (its last step), a step is a true
// end (done, no bootstrap) or the next step is padding (mask 0: the episode ended by time-out,
// and its last observation bootstraps).
void q_targets(std::span<const float> q_online_next, std::span<const float> q_target_next, int actions,
               std::span<const float> rewards, std::span<const float> dones, std::span<const float> mask,
               int columns, double gamma, TargetRule rule, int n_step, std::span<float> out);

struct UpdateStats {
  double loss = 0;
  double mean_q = 0;       // mean Q(o_t, a_t) over unmasked steps
  double grad_norm = 0;    // before clipping
  double flops = 0;        // floating-point operations of the update
};

// The online and target networks, Adam, and the double-Q update.
class DoubleQLearner {
 public:
  DoubleQLearner(const NetworkConfig& network, const UpdateConfig& update, std::uint64_t seed);

  // One update: online forward over tau + 1 steps (once), target forward, targets, masked TD loss,
  // BPTT over tau steps, clipping, Adam, Polyak averaging of the target.
  UpdateStats update(const SequenceBatch& batch);
  // Both networks' products (nn/precision.hpp; resolved).
  void set_precision(nn::Precision precision) {
    online_.set_precision(precision);
    target_.set_precision(precision);
  }

  DrqnNetwork& online() { return online_; }
  DrqnNetwork& target() { return target_; }
  nn::Adam<float>& optimizer() { return adam_; }
  // Updates made so far (hard target copies count them; checkpoints keep them).
  std::int64_t updates() const { return updates_; }
  void set_updates(std::int64_t n) { updates_ = n; }
  const UpdateConfig& config() const { return config_; }
  // Runs on the raw gradients between back-propagation and clipping. Data-parallel training
  // averages them across MPI ranks here, so every rank clips and steps the same numbers.
  void set_gradient_hook(std::function<void(std::span<float>)> hook) { gradient_hook_ = std::move(hook); }

 private:
  UpdateConfig config_;
  std::function<void(std::span<float>)> gradient_hook_;
  DrqnNetwork online_, target_;
  nn::Adam<float> adam_;
  nn::Tensor<float> q_target_, dq_;
  std::vector<float> taken_, y_, grad_;
  std::int64_t updates_ = 0;
};

}  // namespace hernav::rl
