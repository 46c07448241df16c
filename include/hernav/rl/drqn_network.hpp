// The recurrent Q-network (thesis section 3.3): LSTM over the per-step input
// [latent code, position, goal, previous action one-hot] -> Dense + ReLU -> Dense to one Q per action,
// and the double-Q update on a batch of replayed sequences.
#pragma once
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "hernav/core/config_schema.hpp"
#include "hernav/nn/activation.hpp"
#include "hernav/nn/dense.hpp"
#include "hernav/nn/lstm.hpp"
#include "hernav/nn/optim.hpp"

namespace hernav::rl {

// `rl.network` in a config.
struct NetworkConfig {
  int latent = 512;    // autoencoder code
  int position = 2;    // agent x, z (0 for the images-only agents)
  int goal = 2;        // goal x, z
  int actions = 3;     // |A|; the previous action enters as a one-hot of this size
  int lstm_units = 256;
  int fc_units = 512;

  int input_size() const { return latent + position + goal + actions; }

  // Only the hidden sizes are config keys: the input sizes follow from ae.model.latent, rl.inputs
  // and sim.actions (rl::network_for), so they cannot disagree with the encoder and the env.
  template <class V>
  void visit(V& v) {
    v.field("lstm_units", lstm_units, "LSTM hidden size", config::Range{1, 65536});
    v.field("fc_units", fc_units, "hidden dense layer after the LSTM", config::Range{1, 65536});
  }
};

// `rl.update` in a config.
struct UpdateConfig {
  double gamma = 0.98;
  double learning_rate = 1e-3;
  std::string target_update = "polyak";  // polyak: blend after every update; copy: hard copy every copy_every
  double polyak = 0.05;               // target <- (1 - polyak) target + polyak online, every update
  int copy_every = 1000;              // updates between hard copies (the thesis's C)
  std::string loss = "mse";           // mse | huber
  double huber_delta = 1.0;
  std::string target = "double";      // double: Q_target(o', argmax Q_online(o')); target_max: max Q_target(o')
  double clip_value = 0.0;            // clamp gradients to [-v, v]; 0 = off
  double clip_norm = 0.0;             // then scale them to this global norm; 0 = off

  template <class V>
  void visit(V& v) {
    v.field("gamma", gamma, "discount", config::Range{0.0, 1.0});
    v.field("learning_rate", learning_rate, "Adam step size", config::Range{0.0, 1.0});
    v.field("target_update", target_update, "polyak (blend every update) or copy (hard copy every copy_every updates)",
            config::OneOf{"polyak", "copy"});
    v.field("polyak", polyak, "fraction of the online network mixed into the target per update",
            config::Range{0.0, 1.0});
    v.field("copy_every", copy_every, "updates between hard copies of the online network into the target (the thesis's C)",
            config::Range{1, 1e9});
    v.field("loss", loss, "TD loss", config::OneOf{"mse", "huber"});
    v.field("huber_delta", huber_delta, "Huber loss threshold", config::Range{1e-6, 1e6});
    v.field("target", target, "double (double DQN) or target_max (the thesis's max over the target network)",
            config::OneOf{"double", "target_max"});
    v.field("clip_value", clip_value, "clamp each gradient to [-v, v] (0: off)", config::Range{0.0, 1e6});
    v.field("clip_norm", clip_norm, "clip the gradients' global norm (0: off)", config::Range{0.0, 1e6});
  }
};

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

enum class TargetRule { double_q, target_max };
TargetRule target_rule(const std::string& name);  // "double" | "target_max"

// y_i = r_i + gamma (1 - done_i) Q_target(o'_i, a*_i), with a*_i = argmax_a Q_online(o'_i, a)
// (double_q) or argmax_a Q_target(o'_i, a) (target_max). Q rows are `actions` wide, one per i.
void q_targets(std::span<const float> q_online_next, std::span<const float> q_target_next, int actions,
               std::span<const float> rewards, std::span<const float> dones, double gamma, TargetRule rule,
               std::span<float> out);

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
