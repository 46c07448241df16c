// rl.train.envs: one env is exactly algorithm 5's loop as it was; several envs make valid
// episodes, resume exactly at a round's end, and give the same run whatever the threads; and a
// greedy evaluation split in parts (the MPI ranks' shares) equals the unsplit one.
#include <gtest/gtest.h>

#include <numeric>

#include "hernav/core/error.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/agent.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/epsilon.hpp"
#include "hernav/rl/evaluation.hpp"
#include "hernav/rl/latent_cache.hpp"
#include "hernav/rl/latent_transform.hpp"
#include "hernav/rl/replay.hpp"
#include "hernav/rl/trainer.hpp"
#include "hernav/task/nav_task.hpp"
#include "../support/scoped_threads.hpp"
#include "rl_test_support.hpp"

namespace hernav {
namespace {

TEST(ParallelEnvs, OneEnvIsTheLoopOfAlgorithm5) {
  // The loop train_agent ran before rl.train.envs existed, written out: its parameters after
  // the same episodes must be the trainer's, bit for bit (same random streams, same updates).
  test::TinyAgentSetup s("envs_one");
  s.rl.train.episodes = 12;
  s.rl.train.warmup_transitions = 50;
  s.rl.train.updates_per_episode = 3;
  s.rl.epsilon.decay_per = rl::EpsilonDecay::step;
  const std::uint64_t seed = 4;
  test::train_agent(s, seed);

  task::NavTask episodes(s.sim, s.task);
  const rl::NetworkConfig network = rl::network_for(s.rl, s.ae_model.latent, episodes.action_count());
  const task::ObservationLayout layout = rl::layout_for(network, s.sim.grid_size, s.task.success_distance);
  rl::DoubleQLearner learner(network, s.rl.update, seed);
  learner.set_precision(s.precision);
  rl::SequenceReplay replay(s.rl.replay, s.rl.her, episodes.rules());
  rl::EpsilonSchedule epsilon(s.rl.epsilon);
  Rng rng(rl::episode_stream_seed(seed, 0));
  ae::FrozenEncoder encoder(RunFiles(s.run_dir).ae_best());
  task::LatentTable codes(network.latent);
  rl::encode_all_poses(episodes.sim(), encoder, codes);
  const task::LatentTable latents = rl::LatentTransform::fit(codes, codes.scenes(), true, 0).apply(codes);
  rl::Agent actor(learner.online(), layout, latents);
  rl::SequenceBatch batch;
  for (int episode = 0; episode < s.rl.train.episodes; ++episode) {
    episodes.reset(rng);
    rl::Episode lived;
    rl::run_episode(episodes, actor, rng,
                    rl::ActOptions{.epsilon = epsilon.value(), .after_step = [&] { epsilon.after_step(); }}, &lived);
    replay.add(lived, rng);
    if (replay.transitions() >= static_cast<std::size_t>(s.rl.train.warmup_transitions))
      for (int u = 0; u < s.rl.train.updates_per_episode; ++u) {
        replay.fill(replay.sample(rng), layout, latents, batch);
        learner.update(batch);
      }
    epsilon.after_episode();
  }
  ASSERT_GT(learner.updates(), 0);

  const auto c = nn::Checkpoint::load(RunFiles(s.run_dir).agent_latest());
  EXPECT_EQ(c.get_int("learner.updates"), learner.updates());
  rl::DrqnNetwork trained(network, 99);
  nn::get_params(c, "online.", trained.params());
  const auto a = trained.params().values(), b = learner.online().params().values();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin()));
  EXPECT_EQ(c.get_text("rng"), rng.save_state());
}

TEST(ParallelEnvs, SeveralEnvsMakeValidEpisodesAndBatchedUpdates) {
  test::TinyAgentSetup s("envs_three");
  s.rl.train.episodes = 10;  // rounds of 3, 3, 3 and 1
  s.rl.train.envs = 3;
  s.rl.train.warmup_transitions = 0;
  s.rl.train.updates_per_episode = 2;
  const auto summary = test::train_agent(s, 3);
  EXPECT_EQ(summary.episodes, 10);
  EXPECT_EQ(summary.updates, 4 * 2);  // updates_per_episode after each round
  EXPECT_EQ(summary.sequences, summary.updates * 3 * s.rl.replay.batch_size);  // update_batch: scaled
  const auto c = nn::Checkpoint::load(RunFiles(s.run_dir).agent_latest());
  std::vector<std::int32_t> numbers(10), steps(10);
  c.read_array<std::int32_t>("log.episode", numbers);
  c.read_array<std::int32_t>("log.steps", steps);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(numbers[static_cast<std::size_t>(i)], i + 1);
    EXPECT_GE(steps[static_cast<std::size_t>(i)], 1);
    EXPECT_LE(steps[static_cast<std::size_t>(i)], s.task.max_steps);
  }
  // Every step of every env reached the replay (future HER stores no copies), each episode in
  // the log's order: env by env within a round.
  rl::SequenceReplay replay(s.rl.replay, s.rl.her, task::TaskRules(s.task));
  replay.load(c, "replay.");
  ASSERT_EQ(replay.episode_count(), 10u);
  EXPECT_EQ(replay.transitions(), static_cast<std::size_t>(std::accumulate(steps.begin(), steps.end(), 0)));
  for (int i = 0; i < 10; ++i) EXPECT_EQ(replay.episode(i).length(), steps[static_cast<std::size_t>(i)]) << i;
  // The first round's three envs start where the trainer's streams put them: env i resets from
  // the i-th stream split off the rank's episode stream, before anything else draws from it.
  Rng stream(rl::episode_stream_seed(3, 0));
  task::NavTask fresh(s.sim, s.task);
  for (int i = 0; i < 3; ++i) {
    Rng own(stream.split());
    fresh.reset(own);
    const task::TaskState& start = fresh.state();
    const rl::Episode& e = replay.episode(i);
    EXPECT_EQ(e.scene, start.agent.scene) << "env " << i;
    EXPECT_EQ(e.steps[0].pose, start.agent.pose) << "env " << i;
    EXPECT_TRUE(e.goal == start.goal.cast<float>()) << "env " << i;
    EXPECT_EQ(e.first_previous_action, start.previous_action) << "env " << i;
  }
  // Each env lives its own episode: no two of the round's three are the same walk.
  const auto same_walk = [](const rl::Episode& x, const rl::Episode& y) {
    if (x.scene != y.scene || x.goal != y.goal || x.first_previous_action != y.first_previous_action ||
        x.length() != y.length())
      return false;
    for (std::size_t t = 0; t < x.steps.size(); ++t)
      if (x.steps[t].pose != y.steps[t].pose || x.steps[t].action != y.steps[t].action) return false;
    return true;
  };
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      EXPECT_FALSE(same_walk(replay.episode(i), replay.episode(j))) << "envs " << i << " and " << j;
}

TEST(ParallelEnvs, FixedUpdateBatchKeepsTheBatchSize) {
  // update_batch: fixed (OpenAI baselines' parallel rollouts): as many updates per round, each
  // on batch_size sequences whatever envs, so each episode replays a third of what it does above.
  test::TinyAgentSetup s("envs_fixed");
  s.rl.train.episodes = 10;
  s.rl.train.envs = 3;
  s.rl.train.update_batch = rl::UpdateBatch::fixed;
  s.rl.train.warmup_transitions = 0;
  s.rl.train.updates_per_episode = 2;
  const auto summary = test::train_agent(s, 3);
  EXPECT_EQ(summary.episodes, 10);
  EXPECT_EQ(summary.updates, 4 * 2);
  EXPECT_EQ(summary.sequences, summary.updates * s.rl.replay.batch_size);
}

TEST(ParallelEnvs, ResumesExactlyAtTheEndOfARound) {
  test::TinyAgentSetup straight("envs_straight"), resumed("envs_resumed");
  for (auto* s : {&straight, &resumed}) {
    s->rl.train.episodes = 8;
    s->rl.train.envs = 2;
    s->rl.train.warmup_transitions = 50;
    s->rl.train.updates_per_episode = 3;
  }
  test::train_agent(straight, 9);
  test::train_agent(resumed, 9, /*stop_after=*/4);
  const auto second = test::train_agent(resumed, 9);
  EXPECT_EQ(second.start_episode, 4);
  EXPECT_GT(second.updates, 0);  // the resumed call made updates of its own, which are compared below
  const auto a = nn::Checkpoint::load(RunFiles(straight.run_dir).agent_latest());
  const auto b = nn::Checkpoint::load(RunFiles(resumed.run_dir).agent_latest());
  EXPECT_EQ(a.get_int("episode"), 8);
  test::expect_identical_agent_checkpoints(a, b);
}

TEST(ParallelEnvs, ResumingWithOtherEnvsSaysSo) {
  // The checkpoint records envs and update_batch; a resume that changes them goes on, and warns.
  test::TinyAgentSetup s("envs_changed");
  s.rl.train.episodes = 4;
  s.rl.train.envs = 2;
  s.rl.train.warmup_transitions = 0;
  s.rl.train.updates_per_episode = 1;
  test::train_agent(s, 1);
  const auto c = nn::Checkpoint::load(RunFiles(s.run_dir).agent_latest());
  EXPECT_EQ(c.get_int("train.envs"), 2);
  EXPECT_EQ(c.get_text("train.update_batch"), "scaled");

  s.rl.train.episodes = 6;  // the same envs: no warning
  testing::internal::CaptureStderr();
  test::train_agent(s, 1);
  EXPECT_EQ(testing::internal::GetCapturedStderr().find("warning"), std::string::npos);

  s.rl.train.episodes = 8;
  s.rl.train.envs = 1;
  testing::internal::CaptureStderr();
  const auto summary = test::train_agent(s, 1);
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_NE(said.find("was written with rl.train.envs 2 and update_batch scaled; this run goes on with 1"),
            std::string::npos)
      << said;
  EXPECT_EQ(summary.episodes, 8);
}

TEST(ParallelEnvs, ThreadedEnvsGiveTheSameRunEveryTime) {
  // 16 envs: the per-env work runs on worker threads; each env's own stream keeps it repeatable.
  const test::ScopedThreads threads(2);
  test::TinyAgentSetup first("envs_threads_a"), second("envs_threads_b");
  for (auto* s : {&first, &second}) {
    s->rl.train.episodes = 32;
    s->rl.train.envs = 16;
    s->rl.train.warmup_transitions = 0;
    s->rl.train.updates_per_episode = 1;
    s->rl.replay.stored_state = true;
    test::train_agent(*s, 2);
  }
  const auto a = nn::Checkpoint::load(RunFiles(first.run_dir).agent_latest());
  const auto b = nn::Checkpoint::load(RunFiles(second.run_dir).agent_latest());
  EXPECT_GT(a.get_int("learner.updates"), 0);
  test::expect_identical_agent_checkpoints(a, b);
  // Each threaded env's episode is stored whole, under its own place in the round.
  std::vector<std::int32_t> steps(32);
  a.read_array<std::int32_t>("log.steps", steps);
  rl::SequenceReplay replay(first.rl.replay, first.rl.her, task::TaskRules(first.task));
  replay.load(a, "replay.");
  ASSERT_EQ(replay.episode_count(), 32u);
  const std::size_t hidden = static_cast<std::size_t>(first.rl.network.lstm_units);
  for (int i = 0; i < 32; ++i) {
    const int n = steps[static_cast<std::size_t>(i)];
    EXPECT_TRUE(n >= 1 && n <= first.task.max_steps) << n;
    EXPECT_EQ(replay.episode(i).length(), n) << i;
    EXPECT_EQ(replay.episode(i).h.size(), static_cast<std::size_t>(n) * hidden) << i;  // a stored state per step
  }
}

TEST(ParallelEnvs, SplitEvaluationEqualsTheUnsplitOne) {
  test::TinyAgentSetup s("envs_eval");
  task::NavTask episodes(s.sim, rl::evaluation_rules(s.task));
  const rl::NetworkConfig network = rl::network_for(s.rl, s.ae_model.latent, episodes.action_count());
  rl::DrqnNetwork net(network, 6);
  ae::FrozenEncoder encoder(RunFiles(s.run_dir).ae_best());
  task::LatentTable latents(network.latent);
  rl::encode_all_poses(episodes.sim(), encoder, latents);
  rl::Agent agent(net, rl::layout_for(network, s.sim.grid_size, s.task.success_distance), latents);
  const auto whole = rl::evaluate_greedy(episodes, agent, 9, 77, task::GoalSet::train);
  const auto part0 = rl::evaluate_greedy(episodes, agent, 9, 77, task::GoalSet::train, 0, 2);
  const auto part1 = rl::evaluate_greedy(episodes, agent, 9, 77, task::GoalSet::train, 1, 2);
  ASSERT_EQ(part0.size(), 5u);
  ASSERT_EQ(part1.size(), 4u);
  for (std::size_t k = 0; k < whole.size(); ++k) {
    const auto& p = k % 2 ? part1[k / 2] : part0[k / 2];
    EXPECT_EQ(p.episode.start_pose, whole[k].episode.start_pose) << k;
    EXPECT_EQ(p.episode.goal_cell, whole[k].episode.goal_cell) << k;
    EXPECT_EQ(p.actions, whole[k].actions) << k;
    EXPECT_EQ(p.episode.shortest_path_m, whole[k].episode.shortest_path_m) << k;
  }
  // The thesis's protocol: a task whose collisions do not end the episode is refused.
  task::NavTask lenient(s.sim, s.task);
  EXPECT_THROW(rl::evaluate_greedy(lenient, agent, 1, 77, task::GoalSet::train), Error);
}

}  // namespace
}  // namespace hernav
