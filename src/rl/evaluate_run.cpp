#include "hernav/rl/evaluate_run.hpp"

#include "hernav/ae/encoder.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/rl/agent_checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/figures.hpp"
#include "hernav/rl/training_log.hpp"

namespace hernav::rl {

EvalResult evaluate_run(const sim::SimConfig& sim_config, const RlConfig& rl, const std::filesystem::path& run_dir,
                        const EvalRequest& request) {
  const sim::SimConfig config = evaluation_config(sim_config, rl, request.scenes);
  sim::Env env(config);
  ae::FrozenEncoder encoder(encoder_checkpoint(rl, run_dir));
  const NetworkConfig network = network_for(rl, encoder.latent_size(), env.action_count());
  DrqnNetwork online(network, 1);
  LatentTransform latent_transform;
  const std::filesystem::path file = request.checkpoint.empty() ? agent_checkpoint(run_dir) : request.checkpoint;
  if (!std::filesystem::exists(file)) fail(file.string(), ": agent checkpoint not found (run `hernav train` first)");
  const nn::Checkpoint checkpoint = nn::Checkpoint::load(file);
  load_agent_network(checkpoint, file.string(), online, latent_transform);
  online.set_precision(request.precision);

  const LatentTable latents = encode_scenes(env, encoder, latent_transform);
  Agent agent(online, layout_for(network), latents);
  EvalResult result;
  result.agent = std::filesystem::absolute(file);
  result.agent_run = checkpoint.has("lineage.run") ? checkpoint.get_text("lineage.run") : "";
  result.encoder = std::filesystem::absolute(encoder.file());
  result.encoder_run = encoder.run_id();
  std::vector<double> shortest;
  const int episodes = request.episodes > 0 ? request.episodes : rl.eval.episodes;
  result.goals = request.goals.value_or(rl.eval.goals);
  result.outcomes = evaluate_greedy(env, agent, episodes, static_cast<std::uint64_t>(rl.eval.seed),
                                    rules_for(sim_config, rl), result.goals, &shortest);
  result.metrics = summarize(result.outcomes, shortest, env.action_count());
  result.output = request.output.empty() ? run_dir / "eval" : request.output;
  make_directories(result.output);
  const JsonObject used = JsonObject()
                              .add("agent", result.agent.string())
                              .add("agent_run", result.agent_run)
                              .add("encoder", result.encoder.string())
                              .add("encoder_run", result.encoder_run);
  write_file_atomic(result.output / "eval.json",
                    metrics_object(result.metrics).add("goals", config::name_of(result.goals)).add("used", used).str() + "\n");
  plot_evaluation(result.outcomes, result.metrics, env.worlds(), config.agent_height, result.output);
  if (checkpoint.has("log.episode")) {
    TrainingLog log;
    log.load(checkpoint);
    plot_training(log, result.output);
  }
  return result;
}

}  // namespace hernav::rl
