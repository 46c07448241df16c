#include "hernav/rl/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <numeric>

#include "hernav/ae/encoder.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/mpi.hpp"
#include "hernav/core/progress.hpp"
#include "hernav/core/thread_tuner.hpp"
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

std::filesystem::path agent_rank_checkpoint(const std::filesystem::path& run_dir, int rank) {
  return rank == 0 ? agent_checkpoint(run_dir) : run_dir / ("agent_latest.rank" + std::to_string(rank) + ".ckpt");
}

namespace {

// What the training log, ε and the progress need of an episode, as doubles for one allgather.
constexpr std::size_t kEpisodeFields = 5;

// Every rank's episodes of a round, in rank order (with one rank: `mine` itself).
std::vector<EpisodeOutcome> gather_episodes(const std::vector<EpisodeOutcome>& mine) {
  if (!mpi::active()) return mine;
  std::vector<double> packed;
  for (const auto& o : mine)
    packed.insert(packed.end(), {double(o.steps), double(o.success), double(o.collision), double(o.timeout),
                                 o.episode_return});
  const std::vector<double> all = mpi::allgather(packed);
  std::vector<EpisodeOutcome> out(all.size() / kEpisodeFields);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double* p = all.data() + i * kEpisodeFields;
    out[i].steps = static_cast<int>(p[0]);
    out[i].success = p[1] != 0;
    out[i].collision = p[2] != 0;
    out[i].timeout = p[3] != 0;
    out[i].episode_return = p[4];
  }
  return out;
}

// Greedy evaluation, its episodes split across the ranks and gathered back in their order, so
// every rank gets the metrics one process would have computed.
EvalMetrics evaluate_split(sim::Env& env, Agent& actor, int episodes, std::uint64_t seed, const TaskRules& rules) {
  const int actions = env.action_count();
  std::vector<double> shortest;
  const auto mine = evaluate_greedy(env, actor, episodes, seed, rules, &shortest, mpi::rank(), mpi::size());
  if (!mpi::active()) return summarize(mine, shortest, actions);
  // Per episode: its index, success, collision, time-out, steps, metres, shortest metres and the
  // count of each action (the metrics count actions; their order is not needed).
  const std::size_t fields = 7 + static_cast<std::size_t>(actions);
  std::vector<double> packed;
  for (std::size_t j = 0; j < mine.size(); ++j) {
    const auto& o = mine[j];
    packed.insert(packed.end(), {double(mpi::rank() + static_cast<int>(j) * mpi::size()), double(o.success),
                                 double(o.collision), double(o.timeout), double(o.steps), o.path_m, shortest[j]});
    for (int a = 0; a < actions; ++a) packed.push_back(double(std::count(o.actions.begin(), o.actions.end(), a)));
  }
  const std::vector<double> all = mpi::allgather(packed);
  std::vector<EpisodeOutcome> outcomes(static_cast<std::size_t>(episodes));
  std::vector<double> shortest_all(static_cast<std::size_t>(episodes), NAN);
  for (std::size_t i = 0; i + fields <= all.size(); i += fields) {
    const double* p = all.data() + i;
    const auto k = static_cast<std::size_t>(p[0]);
    EpisodeOutcome& o = outcomes.at(k);
    o.success = p[1] != 0;
    o.collision = p[2] != 0;
    o.timeout = p[3] != 0;
    o.steps = static_cast<int>(p[4]);
    o.path_m = p[5];
    shortest_all[k] = p[6];
    for (int a = 0; a < actions; ++a) o.actions.insert(o.actions.end(), static_cast<std::size_t>(p[7 + a]), a);
  }
  return summarize(outcomes, shortest_all, actions);
}

}  // namespace

AgentTrainSummary train_agent(const sim::SimConfig& sim_config, const ae::ModelConfig& ae_model, const RlConfig& rl,
                              const std::filesystem::path& run_dir, std::uint64_t seed, int stop_after) {
  using clock = std::chrono::steady_clock;
  const auto began = clock::now();
  const TrainLoopConfig& tc = rl.train;
  const int rank = mpi::rank(), ranks = mpi::size(), envs = tc.envs;
  if (envs < 1) fail("rl.train.envs: expected at least 1, got ", envs);
  sim::Env env(sim_config);
  sim::SimConfig eval_config = sim_config;
  eval_config.collision_ends_episode = true;  // the thesis's protocol, whatever the training rule
  if (!rl.eval.scenes.empty()) eval_config.scenes = rl.eval.scenes;
  const bool separate_eval = !rl.eval.scenes.empty();

  const NetworkConfig network = network_for(rl, ae_model, env.action_count());
  const ObservationLayout layout = layout_for(network);
  const TaskRules rules = rules_for(sim_config, rl);
  // The same seed on every rank: the networks start identical and the averaged gradients keep
  // them so. Episodes, replay sampling and HER draw from a stream of the rank's own.
  DoubleQLearner learner(network, rl.update, seed);
  if (mpi::active())
    learner.set_gradient_hook([](std::span<float> grads) { mpi::allreduce_mean(grads.data(), grads.size()); });
  SequenceReplay replay(rl.replay, rl.her, rules);
  EpsilonSchedule epsilon(rl.epsilon);
  Rng rng((seed + 1000 * static_cast<std::uint64_t>(rank)) ^ 0xa9e47);
  TrainingLog history;
  int start_episode = 0;

  // Latent codes of every pose, from the frozen encoder.
  const std::filesystem::path encoder_file = tc.encoder.empty() ? run_dir / "ae_best.ckpt" : tc.encoder.path();
  ae::FrozenEncoder encoder(encoder_file, ae_model);
  LatentTable latents(network.latent);
  encode_all_poses(env, encoder, latents);
  LatentScaler scaler;
  if (tc.normalize_latents) scaler = LatentScaler::fit(latents, latents.scenes());

  // Rank 0 keeps the run's checkpoint; every other rank one of its own, for its replay and RNG.
  const auto checkpoint_file = agent_rank_checkpoint(run_dir, rank);
  if (tc.resume && std::filesystem::exists(checkpoint_file)) {
    const nn::Checkpoint c = nn::Checkpoint::load(checkpoint_file);
    const std::int64_t written_by = c.has("train.ranks") ? c.get_int("train.ranks") : 1;
    if (written_by != ranks)
      fail(checkpoint_file.string(), ": written by a run with ", written_by, " MPI rank(s), this one has ", ranks,
           "; resume with as many, or start again with --restart");
    AgentState state{learner, replay, epsilon, rng, history, scaler};
    start_episode = load_agent_state(c, checkpoint_file.string(), network, state);
    log::info("train: resuming from ", checkpoint_file.string(), " at episode ", start_episode);
    // Allowed (a resumed run may be given more envs), but it is then another run.
    const std::int64_t saved_envs = c.has("train.envs") ? c.get_int("train.envs") : envs;
    const std::string saved_batch = c.has("train.update_batch") ? c.get_text("train.update_batch") : tc.update_batch;
    if (saved_envs != envs || saved_batch != tc.update_batch)
      log::warn("train: ", checkpoint_file.string(), " was written with rl.train.envs ", saved_envs,
                " and update_batch ", saved_batch, "; this run goes on with ", envs, " and ", tc.update_batch,
                ", so it is no longer the run an uninterrupted one would have been");
  }
  if (mpi::active()) {
    // A run killed between the ranks' checkpoint writes leaves them at different episodes.
    double lowest = start_episode, highest = start_episode;
    mpi::allreduce_min(std::span<double>(&lowest, 1));
    mpi::allreduce_max(std::span<double>(&highest, 1));
    if (lowest != highest)
      fail("train: the ranks' checkpoints in ", run_dir.string(), " stop at different episodes (", lowest, " to ",
           highest, "); start again with --restart");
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

  // envs > 1: the environments share the loaded scenes (read-only while they step); each draws
  // from a stream split off the rank's stream at the start of every round, so the checkpointed
  // stream alone decides them.
  std::vector<std::unique_ptr<sim::Env>> pool;
  std::vector<Rng> env_rngs(static_cast<std::size_t>(envs));
  std::unique_ptr<BatchAgent> batch_actor;
  if (envs > 1) {
    for (int i = 0; i < envs; ++i) pool.push_back(std::make_unique<sim::Env>(sim_config, env.worlds()));
    batch_actor = std::make_unique<BatchAgent>(learner.online(), layout, latents, envs);
  }

  const auto save = [&](int episode) {
    nn::Checkpoint c;
    AgentState state{learner, replay, epsilon, rng, history, scaler};
    save_agent_state(c, network, rl.inputs, episode, state);
    if (ranks > 1) c.put_int("train.ranks", ranks);
    c.put_int("train.envs", envs);
    c.put_text("train.update_batch", tc.update_batch);
    c.save(checkpoint_file);
    if (rank == 0) history.write_csv(run_dir);
  };

  const int end_episode = stop_after > 0 ? std::min(tc.episodes, start_episode + stop_after) : tc.episodes;
  Progress progress("train", tc.episodes, start_episode);
  std::deque<int> recent;  // successes of the last 100 episodes
  std::int64_t updates = 0, sequences = 0;
  AgentTrainSummary summary;
  summary.start_episode = start_episode;
  mpi::barrier();  // the ranks' loops are timed from the same moment
  const auto loop_began = clock::now();
  SequenceBatch batch;
  std::vector<SequenceSample> samples;
  // One process with one env decays a per-step ε inside the episode, as always; otherwise ε
  // stays put during a round and decays after it by every rank's steps.
  const bool decay_inside = envs == 1 && ranks == 1;
  // A round: `envs` episodes on every rank (fewer in the last), then updates_per_episode updates,
  // each on envs x batch_size sequences per rank (batch_size with update_batch: fixed), the
  // ranks' gradients averaged. With one env and one rank a round is one episode and its updates:
  // the loop of algorithm 5.
  // The thread count changes no result (docs/nn.md), so it may follow the machine's load.
  ThreadTuner episode_threads = phase_tuner(), update_threads = phase_tuner();
  int episode = start_episode;
  while (episode < end_episode) {
    const int round = std::min(envs * ranks, end_episode - episode);
    const int mine = round / ranks + (rank < round % ranks ? 1 : 0);
    std::vector<EpisodeOutcome> outcomes;
    std::vector<Episode> lived;
    episode_threads.run([&] {
      if (envs == 1) {
        if (mine == 1) {
          env.reset(rng);
          lived.emplace_back();
          outcomes.push_back(run_episode(env, actor, epsilon.value(), rng, rules, &lived.back(), [&] {
            if (decay_inside) epsilon.after_step();
          }, rl.replay.stored_state));
        }
      } else if (mine > 0) {
        for (int i = 0; i < mine; ++i) {
          env_rngs[static_cast<std::size_t>(i)] = Rng(rng.split());
          pool[static_cast<std::size_t>(i)]->reset(env_rngs[static_cast<std::size_t>(i)]);
        }
        outcomes = run_episodes(pool, mine, *batch_actor, epsilon.value(), env_rngs, rules, &lived,
                                rl.replay.stored_state);
      }
      double steps = 0;
      for (const auto& o : outcomes) steps += o.steps;
      return steps;
    });
    for (const Episode& e : lived) replay.add(e, rng);

    // Every rank updates or none does: the gradient allreduce is collective.
    double ready =
        replay.episode_count() > 0 && replay.transitions() >= static_cast<std::size_t>(tc.warmup_transitions);
    mpi::allreduce_min(std::span<double>(&ready, 1));
    double loss[2] = {0, 0};  // sum, count
    if (ready > 0)
      update_threads.run([&] {
        for (int u = 0; u < tc.updates_per_episode; ++u) {
          samples.clear();
          for (int i = 0; i < tc.batches_per_update(); ++i) {
            const auto part = replay.sample(rng);
            samples.insert(samples.end(), part.begin(), part.end());
          }
          replay.fill(samples, layout, latents, batch);
          const UpdateStats stats = learner.update(batch);
          sequences += batch.batch();
          loss[0] += stats.loss;
          loss[1] += 1;
          ++updates;
        }
        return double(tc.updates_per_episode);
      });
    mpi::allreduce_sum(loss);
    const double mean_loss = loss[1] > 0 ? loss[0] / loss[1] : NAN;

    // Every rank keeps the same log and ε from all ranks' episodes; rank 0 writes them.
    const std::vector<EpisodeOutcome> all = gather_episodes(outcomes);
    if (!decay_inside)
      for (const auto& o : all)
        for (int k = 0; k < o.steps; ++k) epsilon.after_step();
    for (std::size_t g = 0; g < all.size(); ++g) {
      history.add_episode(episode + static_cast<int>(g) + 1, all[g], epsilon.value(), mean_loss);
      epsilon.after_episode();
      recent.push_back(all[g].success);
      if (recent.size() > 100) recent.pop_front();
    }
    const int before = episode;
    episode += round;

    if (episode / tc.eval_every > before / tc.eval_every || episode == tc.episodes) {
      episode_threads.use_next();
      summary.last_eval =
          evaluate_split(eval_env, eval_actor, tc.eval_episodes, static_cast<std::uint64_t>(rl.eval.seed), rules);
      history.add_eval(episode, summary.last_eval);
      log::info("train: episode ", episode, ": greedy success ", summary.last_eval.success_rate, ", collisions ",
                summary.last_eval.collision_rate, ", SPL ", summary.last_eval.spl);
    }
    if (episode / tc.checkpoint_every > before / tc.checkpoint_every || episode == end_episode) save(episode);
    const double rate = std::accumulate(recent.begin(), recent.end(), 0.0) / double(recent.size());
    progress.update(episode, {{"success", rate}, {"eps", epsilon.value()}, {"loss", mean_loss}});
  }
  progress.finish();
  mpi::barrier();  // episodes/s over all ranks: the loop ends when the slowest rank's does
  const double loop_s = std::chrono::duration<double>(clock::now() - loop_began).count();
  summary.episodes = end_episode;
  summary.updates = updates;
  summary.sequences = sequences;
  summary.seconds = std::chrono::duration<double>(clock::now() - began).count();
  summary.episodes_per_s = loop_s > 0 ? (end_episode - start_episode) / loop_s : 0;
  summary.updates_per_s = loop_s > 0 ? double(updates) / loop_s : 0;
  return summary;
}

}  // namespace hernav::rl
