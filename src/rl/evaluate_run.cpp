#include "hernav/rl/evaluate_run.hpp"

#include "hernav/ae/encoder.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/rl/agent_checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/figures.hpp"
#include "hernav/rl/training_log.hpp"

namespace hernav::rl {

EvalResult evaluate_run(const sim::SimConfig& sim_config, const task::TaskConfig& task_config, const RlConfig& rl,
                        const std::filesystem::path& run_dir, const EvalRequest& request) {
  const sim::SimConfig config = evaluation_scenes(sim_config, rl, request.scenes);
  task::NavTask task(config, evaluation_rules(task_config));
  ae::FrozenEncoder encoder(encoder_checkpoint(rl, run_dir), request.precision);
  const NetworkConfig network = network_for(rl, encoder.latent_size(), task.action_count());
  DrqnNetwork online(network, 1);
  LatentTransform latent_transform;
  const RunFiles files(run_dir);
  const std::filesystem::path file = request.checkpoint.empty() ? files.agent_latest() : request.checkpoint;
  if (!std::filesystem::exists(file)) fail(file.string(), ": agent checkpoint not found (run `hernav train` first)");
  const nn::Checkpoint checkpoint = nn::Checkpoint::load(file);
  load_agent_network(checkpoint, file.string(), online, latent_transform);
  online.set_precision(request.precision);

  const task::LatentTable latents = encode_scenes(task.sim(), encoder, latent_transform);
  Agent agent(online, layout_for(network), latents);
  EvalResult result;
  result.agent = std::filesystem::absolute(file);
  result.agent_run = nn::run_id_of(checkpoint);
  result.encoder = std::filesystem::absolute(encoder.file());
  result.encoder_run = encoder.run_id();
  const int episodes = request.episodes > 0 ? request.episodes : rl.eval.episodes;
  result.goals = request.goals.value_or(rl.eval.goals);
  result.outcomes = evaluate_greedy(task, agent, episodes, static_cast<std::uint64_t>(rl.eval.seed), result.goals);
  result.metrics = task::summarize(result.outcomes, task.action_count());
  result.output = request.output.empty() ? files.eval_dir() : request.output;
  make_directories(result.output);
  const JsonObject used = JsonObject()
                              .add("agent", result.agent.string())
                              .add("agent_run", result.agent_run)
                              .add("encoder", result.encoder.string())
                              .add("encoder_run", result.encoder_run);
  write_file_atomic(RunFiles::metrics(result.output),
                    metrics_object(result.metrics).add("goals", config::name_of(result.goals)).add("used", used).str() + "\n");
  plot_evaluation(result.outcomes, result.metrics, task.sim().worlds(), config.agent_height, result.output);
  if (checkpoint.has("log.episode")) {
    TrainingLog log;
    log.load(checkpoint);
    plot_training(log, result.output);
  }
  return result;
}

}  // namespace hernav::rl
