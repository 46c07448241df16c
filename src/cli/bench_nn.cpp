// `hernav bench nn [CONFIG] [--json] [--res 64,128,256] [--threads N] [--precision P] [--conv-library L]`:
// time the thesis's networks on our kernels (pipeline/bench_nn.hpp measures): the autoencoder's
// forward pass and training step at each resolution and one DRQN double-Q update.
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "hernav/cli/cli.hpp"
#include "hernav/pipeline/bench_nn.hpp"

namespace hernav::cli {

void add_bench_nn(CLI::App& bench) {
  struct Options {
    ConfigOptions config;
    pipeline::NnBenchOptions bench;
    std::string precision, conv_library;
    bool json = false;
  };
  auto* nn = bench.add_subcommand("nn", "time the autoencoder and the DRQN update on hernav's kernels");
  auto opt = std::make_shared<Options>();
  add_config_options(*nn, opt->config, /*with_run_dir=*/false);
  nn->add_flag("--json", opt->json, "print one JSON object on stdout");
  nn->add_option("--res", opt->bench.resolutions, "autoencoder resolutions (default 64,128,256; with CONFIG its ae.model)")
      ->delimiter(',')
      ->check(CLI::Range(32, 1024));
  nn->add_option("--threads", opt->bench.threads, "worker threads (default: the config's threads)")
      ->check(CLI::Range(1, 256));
  nn->add_option("--precision", opt->precision, "the networks' precision (default: the config's precision)")
      ->check(CLI::IsMember(config::word_list<nn::Precision>()));
  nn->add_option("--conv-library", opt->conv_library,
                 "the library of the autoencoder's fp32 convolutions (default: the config's conv_library)")
      ->check(CLI::IsMember(config::word_list<nn::ConvLibrary>()));
  nn->add_option("--iters", opt->bench.iters, "timed autoencoder runs (median)")->check(CLI::Range(1, 1000));
  nn->add_option("--drqn-iters", opt->bench.drqn_iters, "timed DRQN updates (median)")->check(CLI::Range(1, 100000));
  nn->callback([opt] {
    // The thesis's sizes unless a config (a file or --set) was given.
    pipeline::NnBenchOptions options = opt->bench;
    options.config_networks = !opt->config.file.empty() || !opt->config.overrides.empty();
    if (!opt->precision.empty()) options.precision = config::from_name<nn::Precision>(opt->precision);
    if (!opt->conv_library.empty()) options.conv_library = config::from_name<nn::ConvLibrary>(opt->conv_library);
    const pipeline::NnBenchResult r = pipeline::bench_nn(opt->config.load(), options);
    if (opt->json) {
      std::cout << pipeline::to_json(r).str() << "\n";
      return;
    }
    std::cout << std::fixed << "threads " << r.threads << ", " << config::name_of(r.precision)
              << (r.precision == nn::Precision::fp32 ? " on " + std::string(config::name_of(r.conv_library)) : "") << " ("
              << nn::cpu_isa() << "), peak RSS " << std::setprecision(1) << r.peak_rss_mb << " MB\n"
              << std::setprecision(4);
    for (const auto& a : r.autoencoder)
      std::cout << "ae " << a.resolution << ": forward " << a.forward_s << " s, train step " << a.train_step_s << " s\n";
    std::cout << "drqn update: " << std::setprecision(3) << r.drqn_update_s * 1e3 << " ms\n";
  });
}

}  // namespace hernav::cli
