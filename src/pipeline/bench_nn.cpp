#include "hernav/pipeline/bench_nn.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "hernav/ae/autoencoder.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/rng.hpp"
#include "hernav/core/threads.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/drqn_network.hpp"

namespace hernav::pipeline {
namespace {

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

}  // namespace

NnBenchResult bench_nn(const Config& config, const NnBenchOptions& options) {
  NnBenchResult r;
  r.threads = set_thread_count(options.threads > 0 ? options.threads : config.threads);
  r.precision = nn::resolve_precision(options.precision.value_or(config.precision));
  r.conv_library = nn::resolve_conv_library(options.conv_library.value_or(config.conv_library));
  ae::ModelConfig model = options.config_networks ? config.ae.model : ae::ModelConfig{};
  const rl::NetworkConfig network = options.config_networks
                                        ? rl::network_for(config.rl, config.ae.model.latent, sim::action_count(config.sim.actions))
                                        : rl::NetworkConfig{};
  std::vector<int> resolutions = options.resolutions;
  if (resolutions.empty())
    resolutions = options.config_networks ? std::vector<int>{model.resolution} : std::vector<int>{64, 128, 256};
  std::sort(resolutions.begin(), resolutions.end());  // largest last, so peak_rss_mb is its step
  resolutions.erase(std::unique(resolutions.begin(), resolutions.end()), resolutions.end());

  for (const int res : resolutions) {
    model.resolution = res;
    ae::Autoencoder<float> net(model, 1);
    net.set_precision(r.precision, r.conv_library);
    nn::Adam<float> adam(net.params().size(), {1e-3, 0.9, 0.999, 1e-8});
    nn::Tensor<float> x({r.batch, model.channels, res, res});
    Rng rng(7);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<float>(rng.normal());
    NnBenchResult::Autoencoder a;
    a.resolution = res;
    a.parameters = net.params().size();
    a.forward_s = median_seconds(options.iters, [&] { net.forward(x); });
    a.train_step_s = median_seconds(options.iters, [&] { net.train_step(x, adam, 1.0); });
    const double flops = net.forward_flops(r.batch);
    a.forward_gflops = flops / a.forward_s * 1e-9;
    a.train_step_gflops = 3 * flops / a.train_step_s * 1e-9;  // backward ~ 2 x forward
    log::info("ae ", res, "x", res, " batch ", r.batch, " (", a.parameters, " parameters, ", config::name_of(r.precision), "): forward ",
              fixed(a.forward_s, 3), " s (", fixed(a.forward_gflops, 1), " GFLOP/s), train step ", fixed(a.train_step_s, 3),
              " s (", fixed(a.train_step_gflops, 1), " GFLOP/s)");
    r.autoencoder.push_back(a);
  }

  // DRQN: random sequences of tau + 1 = 9 steps, the thesis's sizes unless the config says otherwise.
  const rl::UpdateConfig update = options.config_networks ? config.rl.update : rl::UpdateConfig{};
  rl::DoubleQLearner learner(network, update, 1);
  learner.set_precision(r.precision);
  const rl::SequenceBatch seq = rl::random_sequence_batch(network, r.drqn_sequence, r.batch, 11);
  double update_flops = 0;
  r.drqn_update_s = median_seconds(options.drqn_iters, [&] { update_flops = learner.update(seq).flops; });
  r.drqn_update_flops = update_flops;
  r.drqn_gflops = update_flops / r.drqn_update_s * 1e-9;
  r.drqn_lstm_units = network.lstm_units;
  r.drqn_fc_units = network.fc_units;
  log::info("drqn update (batch ", r.batch, ", seq ", r.drqn_sequence, ", LSTM ", r.drqn_lstm_units, ", FC ",
            r.drqn_fc_units, "): ", fixed(r.drqn_update_s * 1e3, 2), " ms (", fixed(update_flops * 1e-9, 2), " GFLOP, ",
            fixed(r.drqn_gflops, 1), " GFLOP/s)");
  r.peak_rss_mb = peak_rss_mb();
  return r;
}

JsonObject to_json(const NnBenchResult& r) {
  JsonObject forward_s, train_s, forward_gflops, train_gflops;
  for (const auto& a : r.autoencoder) {
    const std::string res = std::to_string(a.resolution);
    forward_s.add(res, a.forward_s);
    train_s.add(res, a.train_step_s);
    forward_gflops.add(res, a.forward_gflops);
    train_gflops.add(res, a.train_step_gflops);
  }
  JsonObject json;
  json.add("ae_forward_s", forward_s)
      .add("ae_train_step_s", train_s)
      .add("ae_forward_gflops", forward_gflops)
      .add("ae_train_step_gflops", train_gflops)
      .add("drqn_update_ms", r.drqn_update_s * 1e3)
      .add("drqn_update_gflop", r.drqn_update_flops * 1e-9)
      .add("drqn_gflops", r.drqn_gflops)
      .add("threads", r.threads)
      .add("precision", config::name_of(r.precision))
      .add("conv_library", config::name_of(r.conv_library))
      .add("cpu_isa", nn::cpu_isa())
      .add("peak_rss_mb", r.peak_rss_mb);
  return json;
}

}  // namespace hernav::pipeline
