// Sequence replay and HER: boundaries, capacity, padding, and goals that were actually reached.
#include <gtest/gtest.h>

#include <set>

#include "hernav/rl/replay.hpp"
#include "hernav/task/reward.hpp"

namespace hernav::rl {
namespace {

// An episode walking along +x from x0 in steps of 0.18 m, `length` steps, in scene `scene`.
// Poses are 1000 * episode_id + t, so every observation says where it came from.
Episode walk(int id, int length, float x0 = 0.0f, int scene = 0) {
  Episode e;
  e.scene = scene;
  e.goal = {x0 + 10.0f, 0.0f};
  e.first_previous_action = 2;
  for (int t = 0; t < length; ++t) {
    EpisodeStep s;
    s.pose = 1000 * id + t;
    s.next_pose = 1000 * id + t + 1;
    s.action = static_cast<std::uint8_t>(t % 3);
    s.position = {x0 + 0.18f * float(t), 0.0f};
    s.next_position = {x0 + 0.18f * float(t + 1), 0.0f};
    e.steps.push_back(s);
  }
  return e;
}

struct Fixture {
  ReplayConfig config;
  HerConfig her;
  task::TaskRules rules{sparse_rules()};
  Fixture() {
    config.sequence_length = 8;
    config.batch_size = 64;
    her.enabled = false;
  }
  static task::TaskConfig sparse_rules() {
    task::TaskConfig rules;
    rules.reward.kind = task::RewardKind::sparse;
    return rules;
  }
};

// A latent table whose code for pose p is (p, p, ...): observations reveal their pose.
task::LatentTable pose_revealing_table(int poses, int dim) {
  task::LatentTable table(dim);
  table.add_scene(poses);
  for (int p = 0; p < poses; ++p)
    for (int d = 0; d < dim; ++d) table.code(0, p)[d] = float(p);
  return table;
}

TEST(Replay, RespectsCapacityByDroppingOldestEpisodes) {
  Fixture f;
  f.config.capacity = 100;
  SequenceReplay replay(f.config, f.her, f.rules);
  Rng rng(1);
  for (int i = 0; i < 10; ++i) replay.add(walk(i, 30), rng);
  EXPECT_LE(replay.transitions(), 100u);
  EXPECT_EQ(replay.episode_count(), 3u);
  EXPECT_EQ(replay.episode(0).steps[0].pose, 7000);  // episodes 7, 8, 9 remain
}

TEST(Replay, NeverSamplesAcrossEpisodeBoundaries) {
  Fixture f;
  SequenceReplay replay(f.config, f.her, f.rules);
  Rng rng(2);
  for (int i = 1; i <= 6; ++i) replay.add(walk(i, 3 + 5 * i), rng);
  task::ObservationLayout layout{4, true, 3};
  const task::LatentTable latents = pose_revealing_table(7000, 4);
  SequenceBatch batch;
  for (int round = 0; round < 20; ++round) {
    const auto samples = replay.sample(rng);
    replay.fill(samples, layout, latents, batch);
    for (int b = 0; b < batch.batch(); ++b) {
      const int episode_id = replay.episode(samples[static_cast<std::size_t>(b)].episode).steps[0].pose / 1000;
      for (int i = 0; i <= batch.steps(); ++i) {
        const float* o = batch.inputs.data() + (std::size_t(i) * batch.batch() + b) * layout.size();
        const bool real = i == 0 || batch.mask[std::size_t((i - 1) * batch.batch() + b)] > 0;
        if (!real) continue;
        EXPECT_EQ(int(o[0]) / 1000, episode_id) << "step " << i;  // the pose belongs to this episode
        EXPECT_EQ(int(o[0]) % 1000, samples[std::size_t(b)].start + i);
      }
    }
  }
}

TEST(Replay, ShortEpisodesArePaddedAndMaskedNotDropped) {
  Fixture f;
  SequenceReplay replay(f.config, f.her, f.rules);
  Rng rng(3);
  replay.add(walk(1, 3), rng);
  const auto samples = replay.sample(rng);
  task::ObservationLayout layout{2, false, 3};
  SequenceBatch batch;
  replay.fill(samples, layout, pose_revealing_table(2000, 2), batch);
  ASSERT_EQ(batch.steps(), 8);
  for (int b = 0; b < batch.batch(); ++b) {
    EXPECT_EQ(samples[std::size_t(b)].start, 0);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(batch.mask[std::size_t(i * batch.batch() + b)], i < 3 ? 1.0f : 0.0f);
    // o_3 is the state after the last step (pose 1003), o_4.. are zero padding.
    const float* o3 = batch.inputs.data() + (3u * batch.batch() + b) * layout.size();
    const float* o4 = batch.inputs.data() + (4u * batch.batch() + b) * layout.size();
    EXPECT_EQ(o3[0], 1003.0f);
    EXPECT_EQ(o4[0], 0.0f);
    // previous action one-hot at o_0 is the episode's random first previous action (2).
    const float* o0 = batch.inputs.data() + std::size_t(b) * layout.size();
    EXPECT_EQ(o0[layout.size() - 1], 1.0f);
  }
}

TEST(Replay, RewardsAndEndsAreRecomputedWithTheRewardFunction) {
  Fixture f;
  SequenceReplay replay(f.config, f.her, f.rules);
  Rng rng(4);
  replay.add(walk(1, 12), rng);
  // Goal at x = 0.18 * 5 = 0.90: step t reaches it (within 0.36) once next x >= 0.54, i.e. t = 2.
  SequenceSample s;
  s.goal = {0.90f, 0.0f};
  s.relabelled = true;
  float rewards[8], dones[8], mask[8];
  replay.targets(s, rewards, dones, mask);
  const auto& e = replay.episode(0);
  for (int t = 0; t < 3; ++t) {
    const double d_t = (e.steps[std::size_t(t)].position - s.goal).norm();
    const double d_n = (e.steps[std::size_t(t)].next_position - s.goal).norm();
    EXPECT_FLOAT_EQ(rewards[t], float(task::sparse_reward(d_t, d_n, false, 0.36)));
  }
  EXPECT_EQ(dones[1], 0.0f);
  EXPECT_EQ(dones[2], 1.0f);
  EXPECT_EQ(rewards[2], 0.0f);
  EXPECT_EQ(mask[3], 0.0f);  // after the true end nothing counts
}

TEST(Replay, WithAStopActionOnlyAStopWithinTheDistanceOfTheRelabelledGoalEndsIt) {
  Fixture f;
  task::TaskConfig stop_rules;  // shaped, so that moves within the distance earn "closer"
  stop_rules.stop_action = true;
  task::TaskRules rules(stop_rules);
  rules.set_stop_index(3);  // three moves, then STOP
  SequenceReplay replay(f.config, f.her, rules);
  Rng rng(4);
  Episode e = walk(1, 8);
  e.steps[4].action = 3;  // STOP at x = 0.72 (its next position stays where it is)
  e.steps[4].next_position = e.steps[4].position;
  e.steps[6].action = 3;  // STOP at x = 1.08
  e.steps[6].next_position = e.steps[6].position;
  replay.add(e, rng);
  float rewards[8], dones[8], mask[8];
  // Goal at x = 0.90: steps 2 and 3 move within 0.36 m without stopping, step 4 stops 0.18 m away.
  SequenceSample s;
  s.goal = {0.90f, 0.0f};
  s.relabelled = true;
  replay.targets(s, rewards, dones, mask);
  for (int t = 0; t < 4; ++t) EXPECT_EQ(dones[t], 0.0f) << "step " << t;
  EXPECT_FLOAT_EQ(rewards[2], -0.1f);  // closer, although within the distance
  EXPECT_EQ(dones[4], 1.0f);
  EXPECT_EQ(rewards[4], 0.0f);  // the success's reward
  EXPECT_EQ(mask[5], 0.0f);
  // Goal at x = 1.80: the first STOP is 1.08 m away, a wrong stop that ends the goal's episode too.
  s.goal = {1.80f, 0.0f};
  replay.targets(s, rewards, dones, mask);
  EXPECT_EQ(dones[4], 1.0f);
  EXPECT_FLOAT_EQ(rewards[4], float(stop_rules.reward.wrong_stop));
}

TEST(Replay, BurnInStepsWarmUpWithoutLoss) {
  Fixture f;
  f.config.burn_in = 3;
  f.config.sequence_length = 4;
  SequenceReplay replay(f.config, f.her, f.rules);
  Rng rng(10);
  replay.add(walk(1, 30), rng);
  task::ObservationLayout layout{2, false, 3};
  SequenceBatch batch;
  const auto samples = replay.sample(rng);
  replay.fill(samples, layout, pose_revealing_table(2000, 2), batch);
  ASSERT_EQ(batch.steps(), 7);
  for (int b = 0; b < batch.batch(); ++b) {
    const auto& s = samples[std::size_t(b)];
    EXPECT_EQ(s.window_start, std::max(0, s.start - 3));
    for (int i = 0; i < 7; ++i) {
      const int t = s.window_start + i;
      const bool in_loss = t >= s.start && t < s.start + 4;
      EXPECT_EQ(batch.mask[std::size_t(i * batch.batch() + b)], in_loss ? 1.0f : 0.0f) << "t " << t;
    }
    // The LSTM sees the window from its first step.
    EXPECT_EQ(batch.inputs.data()[std::size_t(b) * layout.size()], float(1000 + s.window_start));
  }
}

TEST(Replay, LossOnTheLastStepOnly) {
  Fixture f;
  f.config.loss_steps = LossSteps::last;
  SequenceReplay replay(f.config, f.her, f.rules);
  Rng rng(11);
  replay.add(walk(1, 20), rng);
  replay.add(walk(2, 3), rng);
  for (const auto& s : replay.sample(rng)) {
    float rewards[8], dones[8], mask[8];
    replay.targets(s, rewards, dones, mask);
    int ones = 0, at = -1;
    for (int i = 0; i < 8; ++i)
      if (mask[i] > 0) ++ones, at = i;
    EXPECT_EQ(ones, 1);
    EXPECT_EQ(at, std::min(7, replay.episode(s.episode).length() - 1 - s.start));
  }
}

TEST(Her, EveryStrategyRelabelsWithReachedPositions) {
  Rng rng(5);
  const Episode e = walk(1, 20, 1.0f);
  std::set<float> reached;
  for (const auto& s : e.steps) reached.insert(s.next_position.x());
  for (const HerStrategy strategy : {HerStrategy::final, HerStrategy::episode, HerStrategy::future}) {
    for (int k = 0; k < 200; ++k) {
      const int start = int(rng.below(20));
      const Eigen::Vector2f g = relabelled_goal(strategy, e, start, rng).value();
      EXPECT_TRUE(reached.count(g.x())) << g.transpose();
      if (strategy == HerStrategy::final) {
        EXPECT_EQ(g.x(), e.steps.back().next_position.x());
      }
      // future: a position reached at or after the sequence's first step.
      if (strategy == HerStrategy::future) {
        EXPECT_GE(g.x(), e.steps[std::size_t(start)].next_position.x());
      }
    }
  }
}

TEST(Her, ThesisCopiesEndWhereTheyFirstReachTheirGoal) {
  Rng rng(6);
  const Episode e = walk(1, 20);
  const auto copies = thesis_copies(e, 4, task::TaskRules(task::TaskConfig{}), rng);
  ASSERT_EQ(copies.size(), 4u);
  for (const auto& c : copies) {
    EXPECT_TRUE(c.relabelled);
    const float last = c.steps.back().next_position.x();
    EXPECT_LE(std::abs(last - c.goal.x()), 0.36f + 1e-5f);
    for (std::size_t t = 0; t + 1 < c.steps.size(); ++t)
      EXPECT_GT(std::abs(c.steps[t].next_position.x() - c.goal.x()), 0.36f);
  }
}

// With held-out goals, no relabelled goal lies where the filter forbids (a validation block),
// for the sample-time strategies and the thesis's stored copies alike, and the sequences whose
// draws all fell there keep their own goal.
TEST(Her, RelabelsOnlyWithAllowedGoals) {
  const Episode e = walk(1, 20, 1.0f);  // reaches x = 1.18 .. 4.6
  const GoalAllowed below_three = [](int, const Eigen::Vector2f& p) { return p.x() < 3.0f; };
  Rng rng(11);
  int kept = 0;
  for (const HerStrategy strategy : {HerStrategy::episode, HerStrategy::future}) {
    for (int k = 0; k < 300; ++k) {
      const int start = int(rng.below(20));
      const auto g = relabelled_goal(strategy, e, start, rng, below_three);
      if (!g) {
        ++kept;
        continue;
      }
      EXPECT_LT(g->x(), 3.0f) << config::name_of(strategy);
    }
  }
  EXPECT_GT(kept, 0) << "late future starts reach only forbidden positions";
  EXPECT_FALSE(relabelled_goal(HerStrategy::final, e, 0, rng, below_three).has_value()) << "x = 4.6 is forbidden";
  const auto copies = thesis_copies(e, 50, task::TaskRules(task::TaskConfig{}), rng, below_three);
  EXPECT_GT(copies.size(), 30u);
  for (const auto& c : copies) EXPECT_LT(c.goal.x(), 3.0f);

  Fixture f;
  f.her.enabled = true;
  f.her.strategy = HerStrategy::future;
  f.her.k = 4;
  f.config.batch_size = 2000;
  SequenceReplay replay(f.config, f.her, f.rules);
  replay.set_goal_filter(below_three);
  replay.add(e, rng);
  int relabelled = 0;
  for (const auto& s : replay.sample(rng)) {
    if (s.relabelled) {
      ++relabelled;
      EXPECT_LT(s.goal.x(), 3.0f);
    } else {
      EXPECT_EQ(s.goal, e.goal);
    }
  }
  EXPECT_GT(relabelled, 0);
}

TEST(Her, SampleTimeRelabellingFollowsTheRatio) {
  Fixture f;
  f.her.enabled = true;
  f.her.strategy = HerStrategy::future;
  f.her.k = 4;
  f.config.batch_size = 4000;
  SequenceReplay replay(f.config, f.her, f.rules);
  Rng rng(7);
  replay.add(walk(1, 30), rng);
  int relabelled = 0;
  for (const auto& s : replay.sample(rng)) relabelled += s.relabelled;
  EXPECT_NEAR(relabelled / 4000.0, 0.8, 0.03);
}

TEST(Her, ThesisStrategyStoresKCopies) {
  Fixture f;
  f.her.enabled = true;
  f.her.strategy = HerStrategy::thesis;
  f.her.k = 3;
  SequenceReplay replay(f.config, f.her, f.rules);
  Rng rng(8);
  replay.add(walk(1, 10), rng);
  EXPECT_EQ(replay.episode_count(), 4u);
  for (const auto& s : replay.sample(rng)) EXPECT_FALSE(s.relabelled);  // no relabelling at sample time
}

TEST(Replay, CheckpointRoundTripKeepsEveryEpisode) {
  Fixture f;
  SequenceReplay replay(f.config, f.her, f.rules);
  Rng rng(9);
  for (int i = 1; i <= 4; ++i) replay.add(walk(i, 5 * i, 0.5f * i), rng);
  nn::Checkpoint checkpoint;
  replay.save(checkpoint, "replay.");
  const nn::Checkpoint back = nn::Checkpoint::parse(checkpoint.serialize(), "test");
  SequenceReplay loaded(f.config, f.her, f.rules);
  loaded.load(back, "replay.");
  ASSERT_EQ(loaded.episode_count(), replay.episode_count());
  EXPECT_EQ(loaded.transitions(), replay.transitions());
  for (int i = 0; i < 4; ++i) {
    const auto& a = replay.episode(i);
    const auto& b = loaded.episode(i);
    ASSERT_EQ(a.length(), b.length());
    EXPECT_EQ(a.goal, b.goal);
    for (int t = 0; t < a.length(); ++t) {
      EXPECT_EQ(a.steps[std::size_t(t)].pose, b.steps[std::size_t(t)].pose);
      EXPECT_EQ(a.steps[std::size_t(t)].next_position, b.steps[std::size_t(t)].next_position);
    }
  }
}

}  // namespace
}  // namespace hernav::rl

namespace hernav::rl {
namespace {

TEST(Replay, StoredStateStartsSequencesFromTheLivedState) {
  ReplayConfig config;
  config.sequence_length = 4;
  config.batch_size = 16;
  config.stored_state = true;
  SequenceReplay replay(config, HerConfig{false, HerStrategy::future, 4}, task::TaskRules(task::TaskConfig{}));
  Episode e = walk(1, 12);
  const int hidden = 3;
  for (int t = 0; t < 12; ++t)
    for (int k = 0; k < hidden; ++k) e.h.push_back(float(100 * t + k)), e.c.push_back(float(-100 * t - k));
  Rng rng(12);
  replay.add(e, rng);
  SequenceBatch batch;
  const auto samples = replay.sample(rng);
  replay.fill(samples, task::ObservationLayout{2, false, 3}, pose_revealing_table(2000, 2), batch);
  ASSERT_EQ(batch.h0.dim(1), hidden);
  for (int b = 0; b < 16; ++b) {
    const int t = samples[std::size_t(b)].window_start;
    EXPECT_EQ(batch.h0[std::size_t(b * hidden + 1)], float(100 * t + 1));
    EXPECT_EQ(batch.c0[std::size_t(b * hidden + 2)], float(-100 * t - 2));
  }
  nn::Checkpoint c;
  replay.save(c, "r.");
  SequenceReplay back(config, HerConfig{false, HerStrategy::future, 4}, task::TaskRules(task::TaskConfig{}));
  back.load(nn::Checkpoint::parse(c.serialize(), "test"), "r.");
  EXPECT_EQ(back.episode(0).h, replay.episode(0).h);
}

}  // namespace
}  // namespace hernav::rl
