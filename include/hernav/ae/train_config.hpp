// `ae.train`: the autoencoder's training loop (thesis §4.2, table A.1).
#pragma once
#include "hernav/ae/augment_config.hpp"
#include "hernav/core/config_schema.hpp"

namespace hernav::ae {

// How the step size moves over the iterations: constant (the thesis), or a half cosine from
// learning_rate down to a hundredth of it at the last iteration (fine detail comes late).
enum class LrSchedule { constant, cosine };
constexpr auto enum_names(LrSchedule) {
  return config::names<LrSchedule>({{LrSchedule::constant, "constant"}, {LrSchedule::cosine, "cosine"}});
}
// How the linear path's weights start (with ae.model.linear_path): at zero, learnt by Adam from
// there, or at the principal components of the training frames (ae/linear_start.hpp), with the
// convolutions' contributions to the code and the reconstruction starting at zero, so that
// training starts from PCA's reconstruction and the convolutions learn what it misses.
enum class LinearStart { zero, pca };
constexpr auto enum_names(LinearStart) {
  return config::names<LinearStart>({{LinearStart::zero, "zero"}, {LinearStart::pca, "pca"}});
}

// The step size at iteration `it` (0-based) of `iterations`.
double learning_rate_at(LrSchedule schedule, double learning_rate, long it, long iterations);

struct TrainConfig {
  int iterations = 40000;
  int batch_size = 32;
  int eval_batch_size = 16;
  int eval_every = 500;
  int eval_frames = 512;  // a fixed subset of each split, so every evaluation measures the same thing
  double validation_frames = 0.1;  // share of the training rooms' frames held out to pick ae_best.ckpt
  int checkpoint_every = 500;
  double learning_rate = 1e-3;
  LrSchedule lr_schedule = LrSchedule::constant;
  double clip_value = 1.0;  // gradients clipped to [-1, 1] (thesis)
  bool resume = true;
  LinearStart linear_start = LinearStart::zero;
  AugmentConfig augment;  // off by default, as in the thesis

  template <class V>
  void visit(V& v) {
    v.field("iterations", iterations, "training iterations (thesis: 40000)", config::Range{1, 1e9});
    v.field("batch_size", batch_size, "frames per training batch (thesis: 32)", config::Range{1, 100000});
    v.field("eval_batch_size", eval_batch_size, "frames per evaluation batch (thesis: 16)", config::Range{1, 100000});
    v.field("eval_every", eval_every, "evaluate on the validation frames and test rooms every N iterations",
            config::Range{1, 1e9});
    v.field("eval_frames", eval_frames, "frames per split and evaluation (a fixed subset)", config::Range{1, 1e9});
    v.field("validation_frames", validation_frames,
            "share of the training rooms' frames held out from training; ae_best.ckpt is the lowest loss on them",
            config::Range{0.0, 0.5});
    v.field("checkpoint_every", checkpoint_every, "write ae_latest.ckpt every N iterations", config::Range{1, 1e9});
    v.field("learning_rate", learning_rate, "Adam step size (thesis: 1e-3)", config::Range{0.0, 1.0});
    v.field("lr_schedule", lr_schedule,
            "step size over the run: constant (thesis), or cosine from learning_rate to 1 % of it at the last "
            "iteration");
    v.field("clip_value", clip_value, "clip gradients to [-v, v] (thesis: 1; 0: off)", config::Range{0.0, 1e6});
    v.field("resume", resume, "continue from the run folder's ae_latest.ckpt when there is one");
    v.field("linear_start", linear_start,
            "how the linear path (ae.model.linear_path) starts: zero, or pca (the training frames' principal "
            "components by a randomised SVD, the convolutions' part of the code and the picture at zero)");
    v.section("augment", augment);
  }
};

}  // namespace hernav::ae
