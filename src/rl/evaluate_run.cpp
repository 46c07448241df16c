#include "hernav/rl/evaluate_run.hpp"

#include <optional>

#include "hernav/ae/encoder.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/rl/agent_checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/figures.hpp"
#include "hernav/rl/training_log.hpp"
#include "hernav/task/episode_file.hpp"
#include "hernav/task/episode_table.hpp"

namespace hernav::rl {

EvalResult evaluate_run(const sim::SimConfig& sim_config, const task::TaskConfig& task_config, const RlConfig& rl,
                        const std::filesystem::path& run_dir, const EvalRequest& request) {
  std::optional<task::EpisodeFile> episodes_file;
  if (!request.episodes_file.empty()) {
    if (!request.scenes.empty() || request.episodes > 0 || request.goals)
      fail("eval: an episodes file names its scenes, episodes and goals; give it without scenes, a count or goals");
    episodes_file = task::read_episode_file(request.episodes_file);
  }
  const sim::SimConfig config = evaluation_scenes(sim_config, rl, episodes_file ? episodes_file->scenes : request.scenes);
  task::NavTask task(config, collisions_not_fatal(task_config));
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
  // Checked before the slow encoding of every pose.
  const std::vector<task::EpisodeSpec> episodes =
      episodes_file ? task::episodes_on(task, *episodes_file)
                    : draw_evaluation_episodes(task, request.episodes > 0 ? request.episodes : rl.eval.episodes,
                                               static_cast<std::uint64_t>(rl.eval.seed), request.goals.value_or(rl.eval.goals));

  const task::LatentTable latents =
      encode_scenes(task.sim(), encoder, latent_transform, rl.train.latent_cache.path(), rl.depth_strip, rl.map_way);
  Agent agent(online, layout_for(network, config.grid_size, task_config.success_distance), latents);
  agent.set_oracle(rl.oracle);
  EvalResult result;
  result.agent = std::filesystem::absolute(file);
  result.agent_run = nn::run_id_of(checkpoint);
  result.encoder = std::filesystem::absolute(encoder.file());
  result.encoder_run = encoder.run_id();
  result.goals = request.goals.value_or(rl.eval.goals);
  GreedyOutcomes played = evaluate_episodes(task, agent, episodes);
  result.outcomes = std::move(played.thesis);
  result.outcomes_collisions_not_fatal = std::move(played.collisions_not_fatal);
  result.metrics = task::summarize(result.outcomes, task.action_count());
  result.metrics_collisions_not_fatal = task::summarize(result.outcomes_collisions_not_fatal, task.action_count());
  result.output = request.output.empty() ? files.eval_dir() : request.output;
  make_directories(result.output);
  const JsonObject used = JsonObject()
                              .add("agent", result.agent.string())
                              .add("agent_run", result.agent_run)
                              .add("encoder", result.encoder.string())
                              .add("encoder_run", result.encoder_run);
  JsonObject json = metrics_object(result.metrics);
  if (episodes_file) {
    result.episodes_file_crc32 = episodes_file->crc32;
    json.add("episodes_file", JsonObject()
                                  .add("path", std::filesystem::absolute(request.episodes_file).string())
                                  .add("crc32", episodes_file->crc32));
  } else {
    json.add("goals", config::name_of(result.goals));
  }
  json.add("collisions_not_fatal", metrics_object(result.metrics_collisions_not_fatal)).add("used", used);
  write_file_atomic(RunFiles::metrics(result.output), json.str() + "\n");
  std::vector<std::filesystem::path> rooms;
  for (const auto& world : task.sim().worlds()) rooms.push_back(world->scene.file);
  write_file_atomic(RunFiles::episode_table(result.output),
                    task::episode_table_csv(result.outcomes, result.outcomes_collisions_not_fatal, rooms, config.grid_size));
  plot_evaluation(result.outcomes, result.metrics, task.sim().worlds(), config.agent_height, result.output,
                  task.rules().stop_index());
  if (checkpoint.has("log.episode")) {
    TrainingLog log;
    log.load(checkpoint);
    plot_training(log, result.output);
  }
  return result;
}

}  // namespace hernav::rl
