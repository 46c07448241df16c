// `rl.network` and `rl.update`: the recurrent Q-network's sizes and its double-Q update's settings.
// Only config here (no nn): the network itself is drqn_network.hpp.
#pragma once
#include "hernav/core/config_schema.hpp"

namespace hernav::rl {

// `rl.network` in a config.
struct NetworkConfig {
  int latent = 512;    // autoencoder code
  int depth = 0;       // depth strip after the code (rl.depth_strip)
  int visits = 0;      // the visit memory after the strip (rl.visit_memory)
  int way = 0;         // the map's way after the visit memory (rl.map_way)
  int position = 2;    // agent x, z (0 for the images-only agents)
  int goal = 2;        // goal x, z
  int actions = 3;     // |A|; the previous action enters as a one-hot of this size
  bool image = true;   // false: the code's inputs are zeros (rl.inputs: blind)
  int lstm_units = 256;
  int fc_units = 512;

  int input_size() const { return latent + depth + visits + way + position + goal + actions; }

  // Only the hidden sizes are config keys: the input sizes follow from ae.model.latent, rl.depth_strip,
  // rl.visit_memory, rl.map_way, rl.inputs and sim.actions (rl::network_for), so they cannot disagree with the encoder
  // and the env.
  template <class V>
  void visit(V& v) {
    v.field("lstm_units", lstm_units, "LSTM hidden size", config::Range{1, 65536});
    v.field("fc_units", fc_units, "hidden dense layer after the LSTM", config::Range{1, 65536});
  }
};

// rl.update.target_update: polyak blends the target after every update; copy copies it every copy_every.
enum class TargetUpdate { polyak, copy };
constexpr auto enum_names(TargetUpdate) {
  return config::names<TargetUpdate>({{TargetUpdate::polyak, "polyak"}, {TargetUpdate::copy, "copy"}});
}

// rl.update.loss: the TD loss.
enum class LossKind { mse, huber };
constexpr auto enum_names(LossKind) {
  return config::names<LossKind>({{LossKind::mse, "mse"}, {LossKind::huber, "huber"}});
}

// rl.update.target: double: Q_target(o', argmax Q_online(o')); target_max: max Q_target(o').
enum class TargetRule { double_q, target_max };
constexpr auto enum_names(TargetRule) {
  return config::names<TargetRule>({{TargetRule::double_q, "double"}, {TargetRule::target_max, "target_max"}});
}

// `rl.update` in a config.
struct UpdateConfig {
  double gamma = 0.98;
  double learning_rate = 1e-3;
  TargetUpdate target_update = TargetUpdate::polyak;  // polyak: blend after every update; copy: every copy_every
  double polyak = 0.05;               // target <- (1 - polyak) target + polyak online, every update
  int copy_every = 1000;              // updates between hard copies (the thesis's C)
  LossKind loss = LossKind::mse;      // mse | huber
  double huber_delta = 1.0;
  TargetRule target = TargetRule::double_q;  // double | target_max
  double clip_value = 0.0;            // clamp gradients to [-v, v]; 0 = off
  double clip_norm = 0.0;             // then scale them to this global norm; 0 = off
  int n_step = 1;                     // rewards summed before the bootstrap (within a sequence)

  template <class V>
  void visit(V& v) {
    v.field("gamma", gamma, "discount", config::Range{0.0, 1.0});
    v.field("learning_rate", learning_rate, "Adam step size", config::Range{0.0, 1.0});
    v.field("target_update", target_update, "polyak (blend every update) or copy (hard copy every copy_every updates)");
    v.field("polyak", polyak, "fraction of the online network mixed into the target per update",
            config::Range{0.0, 1.0});
    v.field("copy_every", copy_every, "updates between hard copies of the online network into the target (the thesis's C)",
            config::Range{1, 1e9});
    v.field("loss", loss, "TD loss");
    v.field("huber_delta", huber_delta, "Huber loss threshold", config::Range{1e-6, 1e6});
    v.field("target", target, "double (double DQN) or target_max (the thesis's max over the target network)");
    v.field("clip_value", clip_value, "clamp each gradient to [-v, v] (0: off)", config::Range{0.0, 1e6});
    v.field("clip_norm", clip_norm, "clip the gradients' global norm (0: off)", config::Range{0.0, 1e6});
    v.field("n_step", n_step,
            "n-step returns: sum n rewards, then bootstrap (fewer where the sequence or the episode ends first)",
            config::Range{1, 10000});
  }
};

}  // namespace hernav::rl
