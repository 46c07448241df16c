// `hernav bench nn`: the thesis's networks timed on hernav's kernels. The autoencoder's forward
// pass and training step (forward + MSE + backward + clip + Adam) on batches of 32 at each
// resolution; one DRQN double-Q update (batch 32, sequences of 8). Each figure is the median of a
// few runs after a warm-up, as experiments/nn-speed/torch_reference.py does.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "hernav/core/json_writer.hpp"
#include "hernav/pipeline/config.hpp"

namespace hernav::pipeline {

struct NnBenchOptions {
  // The config's networks (ae.model, the DRQN that rl and sim.actions imply, rl.update) rather
  // than the thesis's sizes (the defaults of ae::ModelConfig, rl::NetworkConfig, rl::UpdateConfig).
  bool config_networks = false;
  std::vector<int> resolutions;  // empty: 64, 128 and 256, or ae.model.resolution with config_networks
  int threads = 0;               // 0: the config's threads
  std::optional<nn::Precision> precision;  // empty: the config's precision
  std::optional<nn::ConvLibrary> conv_library;  // empty: the config's conv_library
  int iters = 3;                 // timed autoencoder runs (median)
  int drqn_iters = 50;           // timed DRQN updates (median)
};

struct NnBenchResult {
  struct Autoencoder {
    int resolution = 0;
    std::size_t parameters = 0;
    double forward_s = 0;
    double train_step_s = 0;
    double forward_gflops = 0;
    double train_step_gflops = 0;  // backward counted as twice the forward pass
  };
  int threads = 0;
  nn::Precision precision = nn::Precision::fp32;  // both networks' (resolved)
  nn::ConvLibrary conv_library = nn::ConvLibrary::eigen;  // the autoencoder's fp32 convolutions' (resolved)
  int batch = 32;
  std::vector<Autoencoder> autoencoder;  // by increasing resolution
  int drqn_sequence = 8;
  int drqn_lstm_units = 0;
  int drqn_fc_units = 0;
  double drqn_update_s = 0;
  double drqn_update_flops = 0;
  double drqn_gflops = 0;
  double peak_rss_mb = 0;  // of the process, after the largest resolution's training step
};

NnBenchResult bench_nn(const Config& config, const NnBenchOptions& options);

// {"ae_forward_s": {"64": ..., ...}, "ae_train_step_s": {...}, "ae_forward_gflops": {...},
//  "ae_train_step_gflops": {...}, "drqn_update_ms": ..., "drqn_update_gflop": ..., "drqn_gflops": ...,
//  "threads": ..., "precision": ..., "conv_library": ..., "cpu_isa": ..., "peak_rss_mb": ...}
JsonObject to_json(const NnBenchResult& result);

}  // namespace hernav::pipeline
