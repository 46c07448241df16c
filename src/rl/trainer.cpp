#include "hernav/rl/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <memory>
#include <numeric>

#include "hernav/ae/encoder.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/log.hpp"
#include "hernav/core/mpi.hpp"
#include "hernav/core/progress.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/core/run_id.hpp"
#include "hernav/core/stop_request.hpp"
#include "hernav/core/thread_tuner.hpp"
#include "hernav/rl/agent_checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/rank_share.hpp"
#include "hernav/rl/training_log.hpp"

namespace hernav::rl {

std::uint64_t episode_stream_seed(std::uint64_t seed, int rank) {
  return (seed + 1000 * static_cast<std::uint64_t>(rank)) ^ 0xa9e47;
}

namespace {

using clock = std::chrono::steady_clock;

// The run folder's own encoder (its best autoencoder checkpoint) must come from the autoencoder
// run that the folder's latest autoencoder checkpoint continues: otherwise the folder mixes two
// autoencoder runs (docs/reliability.md). Checkpoints from before run ids carry none and pass.
void check_encoder_lineage(const RlConfig& rl, const std::filesystem::path& run_dir, const ae::FrozenEncoder& encoder) {
  const std::filesystem::path latest = RunFiles(run_dir).ae_latest();
  if (!rl.train.encoder.empty() || encoder.run_id().empty() || !std::filesystem::exists(latest)) return;
  const std::string folder_run = nn::run_id_of(nn::Checkpoint::load(latest));
  if (!folder_run.empty() && folder_run != encoder.run_id())
    fail(encoder.file().string(), " is from autoencoder run ", encoder.run_id(), " but ", latest.string(), " from run ",
         folder_run, "; finish that run with `hernav train-ae` (it rewrites the best checkpoint) or start it again with "
         "`hernav train-ae --restart`");
}

// One training run (thesis algorithm 5) in its parts: the set-up, resuming from the rank's
// checkpoint, a round of episodes, the updates after it, and the evaluation and checkpoint that
// follow. A round is `envs` episodes on every rank (fewer in the last), then updates_per_episode
// updates, each on envs x batch_size sequences per rank (batch_size with update_batch: fixed),
// the ranks' gradients averaged. With one env and one rank a round is one episode and its updates.
class AgentTraining {
 public:
  AgentTraining(const sim::SimConfig& sim_config, const task::TaskConfig& task_config, const RlConfig& rl,
                const std::filesystem::path& run_dir, std::uint64_t seed, nn::Precision precision);

  AgentTrainSummary run(int stop_after);

 private:
  void resume();
  void check_ranks_agree() const;
  std::vector<task::EpisodeRecord> play_round(int mine, std::vector<Episode>& lived);
  double update();  // the mean loss of the round's updates over all ranks (NaN when none ran)
  void record_round(int episode, const std::vector<task::EpisodeRecord>& outcomes, double mean_loss);
  void evaluate(int episode);
  void save(int episode);

  const RlConfig& rl_;
  const TrainLoopConfig& tc_;
  std::filesystem::path run_dir_;
  int rank_ = mpi::rank(), ranks_ = mpi::size(), envs_;
  // One process with one env decays a per-step ε inside the episode, as always; otherwise ε
  // stays put during a round and decays after it by every rank's steps.
  bool decay_inside_;
  task::NavTask task_;
  ae::FrozenEncoder encoder_;  // first: its code's size sizes the network
  NetworkConfig network_;
  task::ObservationLayout layout_;
  // The same seed on every rank: the networks start identical and the averaged gradients keep
  // them so. Episodes, replay sampling and HER draw from a stream of the rank's own.
  DoubleQLearner learner_;
  SequenceReplay replay_;
  EpsilonSchedule epsilon_;
  Rng rng_;
  TrainingLog history_;
  int start_episode_ = 0;
  task::LatentTable latents_;  // every pose's code from the frozen encoder, through latent_transform_
  LatentTransform latent_transform_;
  // Rank 0 keeps the run's checkpoint; every other rank one of its own, for its replay and RNG.
  std::filesystem::path checkpoint_file_;
  // Evaluation follows the thesis's protocol in a task of its own (sharing the loaded scenes
  // unless rl.eval.scenes names others).
  std::unique_ptr<task::NavTask> eval_task_;
  task::LatentTable eval_latents_;
  // envs > 1: the tasks share the loaded scenes (read-only while they step); each draws from a
  // stream split off the rank's stream at the start of every round, so the checkpointed stream
  // alone decides them. One env draws from the rank's stream itself.
  std::vector<std::unique_ptr<task::NavTask>> pool_;
  std::vector<Rng> env_rngs_;
  std::unique_ptr<Agent> actor_, eval_actor_;
  SequenceBatch batch_;
  std::vector<SequenceSample> samples_;
  std::int64_t updates_ = 0, sequences_ = 0;
  std::string run_id_;  // this agent run's (core/run_id.hpp), kept across resumes
  std::deque<int> recent_;  // successes of the last 100 episodes
  task::EvalMetrics last_eval_;
  // When the episode loop began, and the seconds its evaluations took: the evaluation log line
  // gives the training time without them (what a comparison with other trainers counts).
  clock::time_point loop_began_;
  double eval_s_ = 0;
  // The thread count changes no result (docs/nn.md), so each phase may follow the machine's load.
  ThreadTuner episode_threads_ = phase_tuner(), update_threads_ = phase_tuner();
};

AgentTraining::AgentTraining(const sim::SimConfig& sim_config, const task::TaskConfig& task_config, const RlConfig& rl,
                             const std::filesystem::path& run_dir, std::uint64_t seed, nn::Precision precision)
    : rl_(rl),
      tc_(rl.train),
      run_dir_(run_dir),
      envs_(rl.train.envs),
      decay_inside_(rl.train.envs == 1 && mpi::size() == 1),
      task_(sim_config, task_config),
      encoder_(encoder_checkpoint(rl, run_dir), precision),
      network_(network_for(rl, encoder_.latent_size(), task_.action_count())),
      layout_(layout_for(network_, sim_config.grid_size, task_config.success_distance)),
      learner_(network_, rl.update, seed),
      replay_(rl.replay, rl.her, task_.rules()),
      epsilon_(epsilon_for_run(rl.epsilon, rl.train.episodes)),
      rng_(episode_stream_seed(seed, mpi::rank())),
      latents_(encode_scenes(task_.sim(), encoder_, {}, rl.train.latent_cache.path())),
      checkpoint_file_(RunFiles(run_dir).agent_rank(mpi::rank())),
      eval_latents_(network_.latent) {
  if (envs_ < 1) fail("rl.train.envs: expected at least 1, got ", envs_);
  log::info("train: the encoder ", encoder_.file().string(), " codes each frame in ", encoder_.latent_size(), " numbers");
  learner_.set_precision(precision);
  // Held-out goals stay held out from HER too: a relabelled goal must be a training goal.
  if (task_config.goal_split.validation > 0)
    replay_.set_goal_filter([this](int scene, const Eigen::Vector2f& position) {
      const int cell = task_.sim().world(scene).grid->cell_near(position.cast<double>());
      return cell >= 0 && !task_.goal_cells(scene).is_validation[static_cast<std::size_t>(cell)];
    });
  env_rngs_.resize(static_cast<std::size_t>(envs_));
  if (mpi::active())
    learner_.set_gradient_hook([](std::span<float> grads) { mpi::allreduce_mean(grads.data(), grads.size()); });
  check_encoder_lineage(rl, run_dir, encoder_);
  // A resumed run reads its transform from the checkpoint; only a new one fits it (an
  // eigen-decomposition with latent_components).
  if (tc_.resume && std::filesystem::exists(checkpoint_file_))
    resume();
  else
    latent_transform_ = LatentTransform::fit(latents_, latents_.scenes(), tc_.normalize_latents, tc_.latent_components);
  if (run_id_.empty()) run_id_ = new_run_id();
  check_ranks_agree();
  if (!latent_transform_.empty()) latents_ = latent_transform_.apply(latents_);
  latents_ = with_depth_strips(task_.sim(), std::move(latents_), rl.depth_strip, rl.train.latent_cache.path());
  latents_ = with_closed_moves(task_.sim(), std::move(latents_), rl.map_way, rl.train.latent_cache.path());

  const sim::SimConfig eval_scenes = evaluation_scenes(sim_config, rl);
  const task::TaskConfig eval_rules = evaluation_rules(task_config);
  const bool separate_eval = !rl.eval.scenes.empty();
  eval_task_ = separate_eval ? std::make_unique<task::NavTask>(eval_scenes, eval_rules)
                             : std::make_unique<task::NavTask>(eval_scenes, eval_rules, task_.sim().worlds());
  if (separate_eval)
    eval_latents_ = encode_scenes(eval_task_->sim(), encoder_, latent_transform_, rl.train.latent_cache.path(),
                                  rl.depth_strip, rl.map_way);
  actor_ = std::make_unique<Agent>(learner_.online(), layout_, latents_, envs_);
  eval_actor_ = std::make_unique<Agent>(learner_.online(), layout_, separate_eval ? eval_latents_ : latents_);
  actor_->set_oracle(rl.oracle);
  eval_actor_->set_oracle(rl.oracle);
  if (envs_ > 1)
    for (int i = 0; i < envs_; ++i)
      pool_.push_back(std::make_unique<task::NavTask>(sim_config, task_config, task_.sim().worlds()));
}

void AgentTraining::resume() {
  const nn::Checkpoint c = nn::Checkpoint::load(checkpoint_file_);
  const std::int64_t written_by = c.has("train.ranks") ? c.get_int("train.ranks") : 1;
  if (written_by != ranks_)
    fail(checkpoint_file_.string(), ": written by a run with ", written_by, " MPI rank(s), this one has ", ranks_,
         "; resume with as many, or start again with --restart");
  // An agent goes on only with the encoder it was trained on.
  const std::string trained_on = c.has("lineage.encoder_run") ? c.get_text("lineage.encoder_run") : "";
  if (!trained_on.empty() && !encoder_.run_id().empty() && trained_on != encoder_.run_id())
    fail(checkpoint_file_.string(), ": trained on the encoder of autoencoder run ", trained_on, ", but ",
         encoder_.file().string(), " is from run ", encoder_.run_id(), "; start the agent again with `hernav train --restart`");
  if (c.has("lineage.run")) run_id_ = c.get_text("lineage.run");
  AgentState state{learner_, replay_, epsilon_, rng_, history_, latent_transform_};
  start_episode_ = load_agent_state(c, checkpoint_file_.string(), network_, state);
  log::info("train: resuming from ", checkpoint_file_.string(), " at episode ", start_episode_);
  // Allowed (a resumed run may be given more envs), but it is then another run.
  const std::string batch = config::name_of(tc_.update_batch);
  const std::int64_t saved_envs = c.has("train.envs") ? c.get_int("train.envs") : envs_;
  const std::string saved_batch = c.has("train.update_batch") ? c.get_text("train.update_batch") : batch;
  if (saved_envs != envs_ || saved_batch != batch)
    log::warn("train: ", checkpoint_file_.string(), " was written with rl.train.envs ", saved_envs,
              " and update_batch ", saved_batch, "; this run goes on with ", envs_, " and ", batch,
              ", so it is no longer the run an uninterrupted one would have been");
}

void AgentTraining::check_ranks_agree() const {
  if (!mpi::active()) return;
  // A run killed between the ranks' checkpoint writes leaves them at different episodes.
  double lowest = start_episode_, highest = start_episode_;
  mpi::allreduce_min(std::span<double>(&lowest, 1));
  mpi::allreduce_max(std::span<double>(&highest, 1));
  if (lowest != highest)
    fail("train: the ranks' checkpoints in ", run_dir_.string(), " stop at different episodes (", lowest, " to ",
         highest, "); start again with --restart");
}

std::vector<task::EpisodeRecord> AgentTraining::play_round(int mine, std::vector<Episode>& lived) {
  if (mine == 0) return {};
  std::vector<task::NavTask*> tasks;
  std::vector<Rng*> streams;
  if (envs_ == 1) {
    task_.reset(rng_);
    tasks.push_back(&task_);
    streams.push_back(&rng_);
  } else {
    for (std::size_t i = 0; i < static_cast<std::size_t>(mine); ++i) {
      env_rngs_[i] = Rng(rng_.split());
      pool_[i]->reset(env_rngs_[i]);
      tasks.push_back(pool_[i].get());
      streams.push_back(&env_rngs_[i]);
    }
  }
  ActOptions act;
  act.epsilon = epsilon_.value();
  act.store_state = rl_.replay.stored_state;
  if (decay_inside_) act.after_step = [this] { epsilon_.after_step(); };
  return run_episodes(tasks, *actor_, streams, act, &lived);
}

double AgentTraining::update() {
  // Every rank updates or none does: the gradient allreduce is collective.
  double ready =
      replay_.episode_count() > 0 && replay_.transitions() >= static_cast<std::size_t>(tc_.warmup_transitions);
  mpi::allreduce_min(std::span<double>(&ready, 1));
  double loss[2] = {0, 0};  // sum, count
  if (ready > 0)
    update_threads_.run([&] {
      for (int u = 0; u < tc_.updates_per_episode; ++u) {
        samples_.clear();
        for (int i = 0; i < tc_.batches_per_update(); ++i) {
          const auto part = replay_.sample(rng_);
          samples_.insert(samples_.end(), part.begin(), part.end());
        }
        replay_.fill(samples_, layout_, latents_, batch_);
        const UpdateStats stats = learner_.update(batch_);
        sequences_ += batch_.batch();
        loss[0] += stats.loss;
        loss[1] += 1;
        ++updates_;
      }
      return double(tc_.updates_per_episode);
    });
  mpi::allreduce_sum(loss);
  return loss[1] > 0 ? loss[0] / loss[1] : NAN;
}

void AgentTraining::record_round(int episode, const std::vector<task::EpisodeRecord>& outcomes, double mean_loss) {
  // Every rank keeps the same log and ε from all ranks' episodes; rank 0 writes them.
  const std::vector<task::EpisodeRecord> all = gather_episodes(outcomes);
  if (!decay_inside_)
    for (const auto& o : all)
      for (int k = 0; k < o.steps; ++k) epsilon_.after_step();
  for (std::size_t g = 0; g < all.size(); ++g) {
    history_.add_episode(episode + static_cast<int>(g) + 1, all[g], epsilon_.value(), mean_loss);
    epsilon_.after_episode();
    recent_.push_back(all[g].success);
    if (recent_.size() > 100) recent_.pop_front();
  }
}

void AgentTraining::evaluate(int episode) {
  const auto began = clock::now();
  const double learning_s = std::chrono::duration<double>(began - loop_began_).count() - eval_s_;
  episode_threads_.use_next();
  last_eval_ = evaluate_split(*eval_task_, *eval_actor_, tc_.eval_episodes, static_cast<std::uint64_t>(rl_.eval.seed),
                              rl_.eval.goals);
  history_.add_eval(episode, last_eval_);
  log::info("train: episode ", episode, ": greedy success ", last_eval_.success_rate, ", collisions ",
            last_eval_.collision_rate, ", SPL ", last_eval_.spl, ", after ", learning_s,
            " s of training (evaluations left out)");
  eval_s_ += std::chrono::duration<double>(clock::now() - began).count();
}

void AgentTraining::save(int episode) {
  nn::Checkpoint c;
  c.put_text("lineage.run", run_id_);
  if (!encoder_.run_id().empty()) c.put_text("lineage.encoder_run", encoder_.run_id());
  AgentState state{learner_, replay_, epsilon_, rng_, history_, latent_transform_};
  save_agent_state(c, network_, rl_.inputs, episode, state);
  if (ranks_ > 1) c.put_int("train.ranks", ranks_);
  c.put_int("train.envs", envs_);
  c.put_text("train.update_batch", config::name_of(tc_.update_batch));
  c.save(checkpoint_file_);
  if (rank_ == 0) history_.write_csv(run_dir_);
}

AgentTrainSummary AgentTraining::run(int stop_after) {
  const int end_episode = stop_after > 0 ? std::min(tc_.episodes, start_episode_ + stop_after) : tc_.episodes;
  Progress progress("train", tc_.episodes, start_episode_);
  AgentTrainSummary summary;
  summary.start_episode = start_episode_;
  mpi::barrier();  // the ranks' loops are timed from the same moment
  loop_began_ = clock::now();
  int episode = start_episode_;
  while (episode < end_episode) {
    const int round = std::min(envs_ * ranks_, end_episode - episode);
    const int mine = round / ranks_ + (rank_ < round % ranks_ ? 1 : 0);
    std::vector<task::EpisodeRecord> outcomes;
    std::vector<Episode> lived;
    episode_threads_.run([&] {
      outcomes = play_round(mine, lived);
      double steps = 0;
      for (const auto& o : outcomes) steps += o.steps;
      return steps;
    });
    for (const Episode& e : lived) replay_.add(e, rng_);
    const double mean_loss = update();
    record_round(episode, outcomes, mean_loss);
    const int before = episode;
    episode += round;
    if (episode / tc_.eval_every > before / tc_.eval_every || episode == tc_.episodes) evaluate(episode);
    const bool saved = episode / tc_.checkpoint_every > before / tc_.checkpoint_every || episode == end_episode;
    if (saved) save(episode);
    const double rate = std::accumulate(recent_.begin(), recent_.end(), 0.0) / double(recent_.size());
    progress.update(episode, {{"success", rate}, {"eps", epsilon_.value()}, {"loss", mean_loss}});
    if (episode < end_episode) {
      // Every rank stops at the same round, or the others would wait in its collectives.
      double signal = stop_signal();
      mpi::allreduce_max(std::span<double>(&signal, 1));
      if (signal != 0) {
        if (!saved) save(episode);
        progress.finish();
        throw_stopped(cat("train: stopped at episode ", episode, " of ", tc_.episodes, ", saved in ",
                          checkpoint_file_.string()),
                      static_cast<int>(signal), tc_.resume ? "" : "--set rl.train.resume=true");
      }
    }
  }
  progress.finish();
  mpi::barrier();  // episodes/s over all ranks: the loop ends when the slowest rank's does
  const double loop_s = std::chrono::duration<double>(clock::now() - loop_began_).count();
  summary.episodes = end_episode;
  summary.updates = updates_;
  summary.sequences = sequences_;
  summary.episodes_per_s = loop_s > 0 ? (end_episode - start_episode_) / loop_s : 0;
  summary.updates_per_s = loop_s > 0 ? double(updates_) / loop_s : 0;
  summary.last_eval = last_eval_;
  return summary;
}

}  // namespace

AgentTrainSummary train_agent(const sim::SimConfig& sim, const task::TaskConfig& task, const RlConfig& rl,
                              const std::filesystem::path& run_dir, std::uint64_t seed, int stop_after,
                              nn::Precision precision) {
  const auto began = clock::now();
  AgentTraining training(sim, task, rl, run_dir, seed, precision);
  AgentTrainSummary summary = training.run(stop_after);
  summary.seconds = std::chrono::duration<double>(clock::now() - began).count();
  return summary;
}

}  // namespace hernav::rl
