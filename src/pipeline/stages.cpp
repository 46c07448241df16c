#include "hernav/pipeline/stages.hpp"

#include "hernav/core/log.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/core/threads.hpp"
#include "hernav/pipeline/run_dir.hpp"
#include "hernav/pipeline/set_aside.hpp"

namespace hernav::pipeline {

ae::CollectSummary collect(Config config) {
  set_thread_count(config.threads, config.adapt_threads);
  const auto run = prepare_run_dir(config, "collect");
  return ae::collect(config.dataset, config.sim, config.task, run.dir, static_cast<std::uint64_t>(config.seed));
}

ae::TrainSummary train_ae(Config config) {
  const int threads = set_thread_count(config.threads, config.adapt_threads);
  const auto run = prepare_run_dir(config, "train-ae");  // resolves config.precision and conv_library
  const nn::Precision precision = config.precision;
  settle_run_folder(run.dir, Stage::train_ae, config.ae.train.resume, RunFiles(run.dir).ae_latest());
  log::info("train-ae: ", config.ae.train.iterations, " iterations at ", config.ae.model.resolution, "x",
            config.ae.model.resolution, ", ", threads, " threads, ", config::name_of(precision),
            precision == nn::Precision::fp32 ? cat(" on ", config::name_of(config.conv_library)) : std::string(),
            " (", nn::cpu_isa(), ")");
  return ae::train_autoencoder(config.ae, ae::dataset_dir(config.dataset, run.dir), run.dir,
                               static_cast<std::uint64_t>(config.seed), precision, config.conv_library);
}

rl::AgentTrainSummary train(Config config, int stop_after) {
  const int threads = set_thread_count(config.threads, config.adapt_threads);
  const auto run = prepare_run_dir(config, "train");  // resolves config.precision
  const nn::Precision precision = config.precision;
  settle_run_folder(run.dir, Stage::train, config.rl.train.resume, RunFiles(run.dir).agent_latest());
  log::info("train: ", config.rl.train.episodes, " episodes, ", threads, " threads, ", config::name_of(precision),
            " (", nn::cpu_isa(), ")");
  return rl::train_agent(config.sim, config.task, config.rl, run.dir, static_cast<std::uint64_t>(config.seed),
                         stop_after, precision);
}

rl::EvalResult eval(const Config& config, rl::EvalRequest request) {
  set_thread_count(config.threads, config.adapt_threads);
  request.precision = nn::resolve_precision(config.precision);
  return rl::evaluate_run(config.sim, config.task, config.rl, std::filesystem::absolute(config.run_dir), request);
}

}  // namespace hernav::pipeline
