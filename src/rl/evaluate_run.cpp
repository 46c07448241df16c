#include "hernav/rl/evaluate_run.hpp"

#include "hernav/ae/encoder.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/log.hpp"
#include "hernav/rl/agent_checkpoint.hpp"
#include "hernav/rl/figures.hpp"
#include "hernav/rl/latent_cache.hpp"
#include "hernav/rl/trainer.hpp"

namespace hernav::rl {

EvalResult evaluate_run(const sim::SimConfig& sim_config, const ae::ModelConfig& ae_model, const RlConfig& rl,
                        const std::filesystem::path& run_dir, const EvalRequest& request) {
  sim::SimConfig config = sim_config;
  config.collision_ends_episode = true;  // the thesis's protocol
  if (!request.scenes.empty()) {
    config.scenes.clear();
    for (const auto& s : request.scenes) config.scenes.push_back({std::filesystem::absolute(s).string()});
  } else if (!rl.eval.scenes.empty()) {
    config.scenes = rl.eval.scenes;
  }
  sim::Env env(config);
  const NetworkConfig network = network_for(rl, ae_model, env.action_count());
  DrqnNetwork online(network, 1);
  LatentScaler scaler;
  const std::filesystem::path file = request.checkpoint.empty() ? agent_checkpoint(run_dir) : request.checkpoint;
  if (!std::filesystem::exists(file)) fail(file.string(), ": agent checkpoint not found (run `hernav train` first)");
  load_agent_network(nn::Checkpoint::load(file), file.string(), online, scaler);

  const std::filesystem::path encoder_file = rl.train.encoder.empty() ? run_dir / "ae_best.ckpt" : rl.train.encoder.path();
  ae::FrozenEncoder encoder(encoder_file, ae_model);
  LatentTable latents(network.latent);
  encode_all_poses(env, encoder, latents);
  if (!scaler.empty()) scaler.apply(latents);

  Agent agent(online, layout_for(network), latents);
  EvalResult result;
  std::vector<double> shortest;
  const int episodes = request.episodes > 0 ? request.episodes : rl.eval.episodes;
  result.outcomes = evaluate_greedy(env, agent, episodes, static_cast<std::uint64_t>(rl.eval.seed),
                                    rules_for(sim_config, rl), &shortest);
  result.metrics = summarize(result.outcomes, shortest, env.action_count());
  result.output = request.output.empty() ? run_dir / "eval" : request.output;
  make_directories(result.output);
  write_file_atomic(result.output / "eval.json", metrics_json(result.metrics) + "\n");
  plot_evaluation(result.outcomes, result.metrics, env.worlds(), config.agent_height, result.output);
  if (const auto checkpoint = nn::Checkpoint::load(file); checkpoint.has("log.episode")) {
    TrainingLog log;
    log.load(checkpoint);
    plot_training(log, result.output);
  }
  return result;
}

}  // namespace hernav::rl
