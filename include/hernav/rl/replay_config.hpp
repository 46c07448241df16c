// `rl.replay`: the sequence replay's size and shape.
#pragma once
#include "hernav/core/config_schema.hpp"

namespace hernav::rl {

// rl.replay.loss_steps: the TD loss over all tau steps of a sequence, or only the last (eq. 3.5).
enum class LossSteps { all, last };
constexpr auto enum_names(LossSteps) {
  return config::names<LossSteps>({{LossSteps::all, "all"}, {LossSteps::last, "last"}});
}

struct ReplayConfig {
  int capacity = 200000;    // transitions; the oldest episodes go first
  int sequence_length = 8;  // tau
  int batch_size = 32;
  int burn_in = 0;                         // R2D2-style: steps before the sequence that only warm the LSTM up
  LossSteps loss_steps = LossSteps::all;   // all tau steps, or only the last (eq. 3.5)
  bool stored_state = false;               // start sequences from the LSTM state lived, not zeros (R2D2)

  int window() const { return burn_in + sequence_length; }

  template <class V>
  void visit(V& v) {
    v.field("capacity", capacity, "transitions kept (oldest episodes are dropped)", config::Range{1, 1000000000});
    v.field("sequence_length", sequence_length, "tau: steps per replayed sequence", config::Range{1, 10000});
    v.field("batch_size", batch_size, "sequences per update", config::Range{1, 100000});
    v.field("burn_in", burn_in, "steps before each sequence that warm the LSTM up and carry no loss (R2D2)",
            config::Range{0, 10000});
    v.field("loss_steps", loss_steps, "which steps of a sequence the TD loss covers: all, or last (eq. 3.5)");
    v.field("stored_state", stored_state,
            "start each sequence from the LSTM state the agent had there (R2D2), not from zeros");
  }
};

}  // namespace hernav::rl
