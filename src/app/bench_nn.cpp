// `hernav bench nn [CONFIG] [--json] [--res 64,128,256] [--threads N]`: time the thesis's networks
// on our kernels. Autoencoder forward and training step (forward + MSE + backward + clip + Adam) on
// batches of 32 at each resolution; one DRQN double-Q update (batch 32, sequences of 8). Each
// figure is the median of a few runs after a warm-up, as ../shared/tools/torch_reference.py does.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

#include "hernav/ae/autoencoder.hpp"
#include "hernav/app/cli.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/threads.hpp"
#include "hernav/rl/drqn_network.hpp"
#include "hernav/rl/trainer.hpp"

namespace hernav::app {
namespace {

struct BenchNnOptions {
  ConfigOptions config;
  bool json = false;
  std::vector<int> resolutions;
  int threads = 0;
  int iters = 3;
  int drqn_iters = 50;
};

template <class F>
double median_seconds(int iters, F&& run) {
  run();  // warm-up: allocates every buffer
  std::vector<double> times;
  for (int i = 0; i < iters; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

void run_bench(const BenchNnOptions& opt) {
  const bool given_config = !opt.config.file.empty() || !opt.config.overrides.empty();
  const Config config = opt.config.load();
  const int threads = set_thread_count(opt.threads > 0 ? opt.threads : config.threads);
  ae::ModelConfig model = given_config ? config.ae.model : ae::ModelConfig{};
  rl::NetworkConfig network = given_config
                                  ? rl::network_for(config.rl, config.ae.model, config.sim.actions == "extended" ? 6 : 3)
                                  : rl::NetworkConfig{};
  std::vector<int> resolutions = opt.resolutions;
  if (resolutions.empty()) resolutions = given_config ? std::vector<int>{model.resolution} : std::vector<int>{64, 128, 256};
  std::sort(resolutions.begin(), resolutions.end());  // largest last, so peak_rss_mb is its step
  const int batch = 32;

  std::map<int, double> forward_s, train_s, forward_gflops, train_gflops;
  for (const int res : resolutions) {
    model.resolution = res;
    ae::Autoencoder<float> net(model, 1);
    nn::Adam<float> adam(net.params().size(), {1e-3, 0.9, 0.999, 1e-8});
    nn::Tensor<float> x({batch, model.channels, res, res});
    Rng rng(7);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.normal());
    forward_s[res] = median_seconds(opt.iters, [&] { net.forward(x); });
    train_s[res] = median_seconds(opt.iters, [&] { net.train_step(x, adam, 1.0); });
    const double flops = net.forward_flops(batch);
    forward_gflops[res] = flops / forward_s[res] * 1e-9;
    train_gflops[res] = 3 * flops / train_s[res] * 1e-9;  // backward ~ 2 x forward
    log::info("ae ", res, "x", res, " batch ", batch, " (", net.params().size(), " parameters): forward ",
              fixed(forward_s[res], 3), " s (", fixed(forward_gflops[res], 1), " GFLOP/s), train step ",
              fixed(train_s[res], 3), " s (", fixed(train_gflops[res], 1), " GFLOP/s)");
  }

  // DRQN: random sequences of tau + 1 = 9 steps, the thesis's sizes unless the config says otherwise.
  rl::UpdateConfig update = given_config ? config.rl.update : rl::UpdateConfig{};
  rl::DoubleQLearner learner(network, update, 1);
  const int tau = 8;
  const rl::SequenceBatch seq = rl::random_sequence_batch(network, tau, batch, 11);
  double update_flops = 0;
  const double drqn_s = median_seconds(opt.drqn_iters, [&] { update_flops = learner.update(seq).flops; });
  const double drqn_gflops = update_flops / drqn_s * 1e-9;
  log::info("drqn update (batch ", batch, ", seq ", tau, ", LSTM ", network.lstm_units, ", FC ", network.fc_units,
            "): ", fixed(drqn_s * 1e3, 2), " ms (", fixed(update_flops * 1e-9, 2), " GFLOP, ", fixed(drqn_gflops, 1),
            " GFLOP/s)");

  const double rss = peak_rss_mb();
  if (opt.json) {
    auto object = [](const std::map<int, double>& m, int digits) {
      std::string s = "{";
      for (auto it = m.begin(); it != m.end(); ++it)
        s += (it == m.begin() ? "" : ", ") + ("\"" + std::to_string(it->first) + "\": ") + fixed(it->second, digits);
      return s + "}";
    };
    std::cout << "{\"ae_forward_s\": " << object(forward_s, 4) << ", \"ae_train_step_s\": " << object(train_s, 4)
              << ", \"ae_forward_gflops\": " << object(forward_gflops, 1)
              << ", \"ae_train_step_gflops\": " << object(train_gflops, 1)
              << ", \"drqn_update_ms\": " << fixed(drqn_s * 1e3, 3) << ", \"drqn_update_gflop\": "
              << fixed(update_flops * 1e-9, 3) << ", \"drqn_gflops\": " << fixed(drqn_gflops, 1)
              << ", \"threads\": " << threads << ", \"peak_rss_mb\": " << fixed(rss, 1) << "}\n";
  } else {
    std::cout << "threads " << threads << ", peak RSS " << fixed(rss, 1) << " MB\n";
    for (const int res : resolutions)
      std::cout << "ae " << res << ": forward " << fixed(forward_s[res], 4) << " s, train step "
                << fixed(train_s[res], 4) << " s\n";
    std::cout << "drqn update: " << fixed(drqn_s * 1e3, 3) << " ms\n";
  }
}

}  // namespace

void add_bench_nn(CLI::App& bench) {
  auto* nn = bench.add_subcommand("nn", "time the autoencoder and the DRQN update on hernav's kernels");
  auto opt = std::make_shared<BenchNnOptions>();
  add_config_options(*nn, opt->config, /*with_run_dir=*/false);
  nn->add_flag("--json", opt->json, "print one JSON object on stdout");
  nn->add_option("--res", opt->resolutions, "autoencoder resolutions (default 64,128,256; with CONFIG its ae.model)")
      ->delimiter(',')
      ->check(CLI::Range(32, 1024));
  nn->add_option("--threads", opt->threads, "worker threads (default: the config's threads)")->check(CLI::Range(1, 256));
  nn->add_option("--iters", opt->iters, "timed autoencoder runs (median)")->check(CLI::Range(1, 1000));
  nn->add_option("--drqn-iters", opt->drqn_iters, "timed DRQN updates (median)")->check(CLI::Range(1, 100000));
  nn->callback([opt] { run_bench(*opt); });
}

}  // namespace hernav::app
