#include "hernav/rl/trainer.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <numeric>

#include "hernav/ae/encoder.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/progress.hpp"
#include "hernav/rl/agent_checkpoint.hpp"
#include "hernav/rl/latent_cache.hpp"
#include "hernav/rl/training_log.hpp"

namespace hernav::rl {

NetworkConfig network_for(const RlConfig& rl, const ae::ModelConfig& ae_model, int actions) {
  NetworkConfig n = rl.network;
  n.latent = ae_model.latent;
  n.position = rl.positions() ? 2 : 0;
  n.goal = 2;
  n.actions = actions;
  return n;
}

ObservationLayout layout_for(const NetworkConfig& network) {
  return ObservationLayout{network.latent, network.position > 0, network.actions};
}

TaskRules rules_for(const sim::SimConfig& sim, const RlConfig& rl) {
  return TaskRules{sim.success_distance, sim.collision_ends_episode, rl.reward};
}

std::filesystem::path agent_checkpoint(const std::filesystem::path& run_dir) { return run_dir / "agent_latest.ckpt"; }

AgentTrainSummary train_agent(const sim::SimConfig& sim_config, const ae::ModelConfig& ae_model, const RlConfig& rl,
                              const std::filesystem::path& run_dir, std::uint64_t seed, int stop_after) {
  using clock = std::chrono::steady_clock;
  const auto began = clock::now();
  const TrainLoopConfig& tc = rl.train;
  sim::Env env(sim_config);
  sim::SimConfig eval_config = sim_config;
  eval_config.collision_ends_episode = true;  // the thesis's protocol, whatever the training rule
  if (!rl.eval.scenes.empty()) eval_config.scenes = rl.eval.scenes;
  const bool separate_eval = !rl.eval.scenes.empty();

  const NetworkConfig network = network_for(rl, ae_model, env.action_count());
  const ObservationLayout layout = layout_for(network);
  const TaskRules rules = rules_for(sim_config, rl);
  DoubleQLearner learner(network, rl.update, seed);
  SequenceReplay replay(rl.replay, rl.her, rules);
  EpsilonSchedule epsilon(rl.epsilon);
  Rng rng(seed ^ 0xa9e47);
  TrainingLog history;
  int start_episode = 0;

  // Latent codes of every pose, from the frozen encoder.
  const std::filesystem::path encoder_file = tc.encoder.empty() ? run_dir / "ae_best.ckpt" : tc.encoder.path();
  ae::FrozenEncoder encoder(encoder_file, ae_model);
  LatentTable latents(network.latent);
  encode_all_poses(env, encoder, latents);
  LatentScaler scaler;
  if (tc.normalize_latents) scaler = LatentScaler::fit(latents, latents.scenes());

  const auto checkpoint_file = agent_checkpoint(run_dir);
  if (tc.resume && std::filesystem::exists(checkpoint_file)) {
    const nn::Checkpoint c = nn::Checkpoint::load(checkpoint_file);
    AgentState state{learner, replay, epsilon, rng, history, scaler};
    start_episode = load_agent_state(c, checkpoint_file.string(), network, state);
    log::info("train: resuming from ", checkpoint_file.string(), " at episode ", start_episode);
  }
  if (!scaler.empty()) scaler.apply(latents);

  // Evaluation follows the thesis's protocol in an env of its own (sharing the loaded scenes).
  sim::Env eval_env = separate_eval ? sim::Env(eval_config) : sim::Env(eval_config, env.worlds());
  LatentTable eval_latents(network.latent);
  if (separate_eval) {
    encode_all_poses(eval_env, encoder, eval_latents);
    if (!scaler.empty()) scaler.apply(eval_latents);
  }
  Agent actor(learner.online(), layout, latents);
  Agent eval_actor(learner.online(), layout, separate_eval ? eval_latents : latents);

  const auto save = [&](int episode) {
    nn::Checkpoint c;
    AgentState state{learner, replay, epsilon, rng, history, scaler};
    save_agent_state(c, network, rl.inputs, episode, state);
    c.save(checkpoint_file);
    history.write_csv(run_dir);
  };

  const int end_episode = stop_after > 0 ? std::min(tc.episodes, start_episode + stop_after) : tc.episodes;
  Progress progress("train", tc.episodes, start_episode);
  std::deque<int> recent;  // successes of the last 100 episodes
  std::int64_t updates = 0;
  AgentTrainSummary summary;
  summary.start_episode = start_episode;
  const auto loop_began = clock::now();
  SequenceBatch batch;
  for (int episode = start_episode; episode < end_episode; ++episode) {
    env.reset(rng);
    Episode lived;
    const EpisodeOutcome outcome =
        run_episode(env, actor, epsilon.value(), rng, rules, &lived, [&] { epsilon.after_step(); },
                    rl.replay.stored_state);
    replay.add(lived, rng);
    double loss_sum = 0;
    int loss_count = 0;
    if (replay.transitions() >= static_cast<std::size_t>(tc.warmup_transitions))
      for (int u = 0; u < tc.updates_per_episode; ++u) {
        replay.fill(replay.sample(rng), layout, latents, batch);
        const UpdateStats stats = learner.update(batch);
        loss_sum += stats.loss;
        ++loss_count;
        ++updates;
      }
    history.add_episode(episode + 1, outcome, epsilon.value(), loss_count ? loss_sum / loss_count : NAN);
    epsilon.after_episode();
    recent.push_back(outcome.success);
    if (recent.size() > 100) recent.pop_front();

    if ((episode + 1) % tc.eval_every == 0 || episode + 1 == tc.episodes) {
      std::vector<double> shortest;
      const auto outcomes = evaluate_greedy(eval_env, eval_actor, tc.eval_episodes,
                                            static_cast<std::uint64_t>(rl.eval.seed), rules, &shortest);
      summary.last_eval = summarize(outcomes, shortest, env.action_count());
      history.add_eval(episode + 1, summary.last_eval);
      log::info("train: episode ", episode + 1, ": greedy success ", summary.last_eval.success_rate, ", collisions ",
                summary.last_eval.collision_rate, ", SPL ", summary.last_eval.spl);
    }
    if ((episode + 1) % tc.checkpoint_every == 0 || episode + 1 == end_episode) save(episode + 1);
    const double rate = std::accumulate(recent.begin(), recent.end(), 0.0) / double(recent.size());
    progress.update(episode + 1, {{"success", rate}, {"eps", epsilon.value()}, {"loss", loss_count ? loss_sum / loss_count : NAN}});
  }
  progress.finish();
  const double loop_s = std::chrono::duration<double>(clock::now() - loop_began).count();
  summary.episodes = end_episode;
  summary.updates = updates;
  summary.seconds = std::chrono::duration<double>(clock::now() - began).count();
  summary.episodes_per_s = loop_s > 0 ? (end_episode - start_episode) / loop_s : 0;
  summary.updates_per_s = loop_s > 0 ? double(updates) / loop_s : 0;
  return summary;
}

}  // namespace hernav::rl
