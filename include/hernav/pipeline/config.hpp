// The whole configuration of a hernav run: one section per module, each defined by its module.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "hernav/ae/ae_config.hpp"
#include "hernav/ae/dataset_config.hpp"
#include "hernav/core/config_schema.hpp"
#include "hernav/nn/precision.hpp"
#include "hernav/rl/rl_config.hpp"
#include "hernav/sim/sim_config.hpp"
#include "hernav/task/task_config.hpp"

namespace hernav::pipeline {

struct Config {
  std::string run_dir = "runs/default";  // relative to the current folder, not the config file
  int seed = 1;
  int threads = 2;
  bool adapt_threads = true;
  // fp32 until the default preset's bf16 autoencoder is shown as good as its fp32 one (experiments/bf16/).
  nn::Precision precision = nn::Precision::fp32;
  // Eigen, the reference (the same bits on any thread count), unless a preset asks for speed.
  nn::ConvLibrary conv_library = nn::ConvLibrary::eigen;
  sim::SimConfig sim;
  task::TaskConfig task;
  ae::DatasetConfig dataset;
  ae::AeConfig ae;
  rl::RlConfig rl;

  template <class V>
  void visit(V& v) {
    v.field("run_dir", run_dir, "folder shared by all stages of one pipeline (relative to the current folder)");
    v.field("seed", seed, "seed of every random stream of the run", config::Range{0, 2147483647});
    v.field("threads", threads, "worker threads (OpenMP); 0 = OMP_NUM_THREADS or all cores",
            config::Range{0, 256});
    v.field("adapt_threads", adapt_threads,
            "train and train-ae run their repeated work (updates, episodes, autoencoder steps) on `threads` "
            "or on one thread, whichever is timed faster now (one is, several times, while other processes "
            "keep a core busy); no result depends on the thread count (docs/scaling.md)");
    v.field("precision", precision,
            "arithmetic of the networks' products (the autoencoder's convolutions and dense layers in "
            "train-ae, the Q-network's LSTM and dense layers in train and eval): fp32 (portable; the "
            "autoencoder's convolutions on the library conv_library names), "
            "bf16 (operands and activations in bfloat16 through oneDNN; fp32 accumulation, weights, Adam and "
            "loss), or auto (bf16 where the CPU has AMX or AVX512-BF16, else fp32); docs/nn.md");
    v.field("conv_library", conv_library,
            "which library runs the autoencoder's convolutions in fp32 in train-ae and bench nn (bf16 runs on "
            "oneDNN always): eigen (hernav's own, the same bits on any thread count), onednn (oneDNN's JIT "
            "kernels; faster on AVX2; train-ae then keeps `threads`), or auto (per CPU class as measured: "
            "onednn on AVX2, else eigen); the agent's encoder runs on eigen everywhere; docs/nn.md");
    v.section("sim", sim);
    v.section("task", task);
    v.section("dataset", dataset);
    v.section("ae", ae);
    v.section("rl", rl);
  }
};

// The config a command runs with: the file (or the bundled default when none is given), then
// every --set, then checks that span several keys.
Config load_config(const std::string& file, const std::vector<std::string>& overrides);

// Where the bundled data (configs/, scenes/) lives: $HERNAV_DATA_DIR or the source tree.
std::filesystem::path data_dir();

}  // namespace hernav::pipeline
