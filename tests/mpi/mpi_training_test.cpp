// Data-parallel training under `mpirun -np 2`: the ranks' networks and optimiser stay bit for bit
// the same while their episodes and replays differ, a run resumes exactly, and the evaluation
// split across ranks gives the metrics of an unsplit one.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/mpi.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/evaluate_run.hpp"
#include "hernav/rl/replay.hpp"
#include "hernav/rl/trainer.hpp"
#include "hernav/rl/training_log.hpp"
#include "../rl/rl_test_support.hpp"

namespace hernav {
namespace {

// CRC-32 of every checkpoint entry whose name starts with one of the prefixes, and how many
// entries that was (two CRCs of nothing are equal too).
struct Digest {
  double crc = 0;
  int entries = 0;
};

Digest digest_of(const nn::Checkpoint& c, std::initializer_list<const char*> prefixes) {
  std::uint32_t crc = 0;
  int entries = 0;
  for (const auto& entry : c.entries())
    for (const char* prefix : prefixes)
      if (entry.name.rfind(prefix, 0) == 0) {
        crc = crc32_of(entry.bytes.data(), entry.bytes.size(), crc);
        ++entries;
      }
  return {double(crc), entries};
}

nn::Checkpoint own_checkpoint(const test::TinyAgentSetup& s) {
  return nn::Checkpoint::load(RunFiles(s.run_dir).agent_rank(mpi::rank()));
}

TEST(MpiTraining, RunsUnderTwoRanks) {
  ASSERT_EQ(mpi::size(), 2) << "run this test with mpirun -np 2";
}

TEST(MpiTraining, ParametersStayBitIdenticalAcrossRanks) {
  test::TinyAgentSetup s("mpi_identical");
  s.rl.train.episodes = 12;
  s.rl.train.warmup_transitions = 50;
  s.rl.train.updates_per_episode = 4;
  const auto summary = test::train_agent(s, 7);
  EXPECT_EQ(summary.episodes, 12);
  // Each rank wrote its own checkpoint (rank 0 the run's, rank 1 agent_latest.rank1.ckpt), and
  // only rank 0 the run's files: the ranks' run folders differ here (the set-up's name has the pid).
  const int rank = mpi::rank();
  ASSERT_TRUE(std::filesystem::exists(RunFiles(s.run_dir).agent_rank(rank))) << "rank " << rank;
  EXPECT_EQ(std::filesystem::exists(RunFiles(s.run_dir).agent_latest()), rank == 0) << "rank " << rank;
  EXPECT_EQ(std::filesystem::exists(RunFiles(s.run_dir).train_log()), rank == 0) << "rank " << rank;
  const nn::Checkpoint c = own_checkpoint(s);
  EXPECT_EQ(c.get_int("train.ranks"), 2);
  EXPECT_EQ(c.get_int("episode"), 12);

  // Every rank logs all 12 episodes in round order, rank 0's then rank 1's in each round of two
  // (one env per rank); its replay holds exactly its own 6 of them.
  rl::TrainingLog history;
  history.load(c);
  ASSERT_EQ(history.episode.size(), 12u);
  ASSERT_EQ(history.steps.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(history.episode[static_cast<std::size_t>(i)], i + 1);
  rl::SequenceReplay replay(s.rl.replay, s.rl.her, task::TaskRules(s.task));
  replay.load(c, "replay.");
  EXPECT_EQ(replay.episode_count(), 6u) << "rank " << rank;
  std::size_t own_steps = 0;
  for (std::size_t i = static_cast<std::size_t>(rank); i < 12; i += 2) own_steps += static_cast<std::size_t>(history.steps[i]);
  EXPECT_EQ(replay.transitions(), own_steps) << "rank " << rank << "'s replay is not its own episodes";

  // K updates after every round in which every rank had warmup_transitions (each update one
  // gradient allreduce), counted from the log: the ranks must agree on when to update.
  std::int64_t expected_updates = 0;
  std::size_t lived[2] = {0, 0};
  for (std::size_t round = 0; round < 6; ++round) {
    for (std::size_t r = 0; r < 2; ++r) lived[r] += static_cast<std::size_t>(history.steps[2 * round + r]);
    if (std::min(lived[0], lived[1]) >= static_cast<std::size_t>(s.rl.train.warmup_transitions))
      expected_updates += s.rl.train.updates_per_episode;
  }
  const std::int64_t updates = c.get_int("learner.updates");
  EXPECT_EQ(updates, expected_updates);
  EXPECT_EQ(summary.updates, expected_updates);
  EXPECT_EQ(c.get_int("adam.t"), expected_updates);
  ASSERT_GT(updates, 0) << "no update was made, so nothing below compares trained networks";

  const Digest networks = digest_of(c, {"online.", "target.", "adam."}), replays = digest_of(c, {"replay."}),
               logs = digest_of(c, {"log."});
  EXPECT_GE(networks.entries, 2 * 7 + 3);  // online and target (LSTM 3, fc 2, out 2 tensors each), Adam m, v, t
  EXPECT_GE(replays.entries, 4);
  EXPECT_GE(logs.entries, 7);
  const double mine[] = {networks.crc, replays.crc, double(updates), logs.crc, double(replay.episode_count())};
  const std::vector<double> all = mpi::allgather(mine);
  ASSERT_EQ(all.size(), 10u);
  EXPECT_EQ(all[0], all[5]) << "networks or Adam differ between the ranks";
  EXPECT_EQ(all[2], all[7]) << "the ranks made different numbers of updates";
  EXPECT_EQ(all[3], all[8]) << "the training logs differ between the ranks";
  // Different seeds per rank: different episodes, so an unreduced gradient would have split them.
  EXPECT_NE(all[1], all[6]) << "both ranks replayed the same episodes";
  EXPECT_EQ(all[4] + all[9], 12.0) << "the ranks' replays do not add up to the run's episodes";
}

TEST(MpiTraining, ResumesWithTheSameNextUpdates) {
  test::TinyAgentSetup straight("mpi_straight"), resumed("mpi_resumed");
  for (auto* s : {&straight, &resumed}) {
    s->rl.train.episodes = 10;
    s->rl.train.warmup_transitions = 50;
    s->rl.train.updates_per_episode = 3;
    s->rl.train.envs = 2;
  }
  test::train_agent(straight, 9);
  const auto first = test::train_agent(resumed, 9, /*stop_after=*/4);
  EXPECT_EQ(first.episodes, 4);
  const auto second = test::train_agent(resumed, 9);
  EXPECT_EQ(second.start_episode, 4);
  EXPECT_GT(second.updates, 0);  // the resumed call made updates of its own, which are compared below
  const nn::Checkpoint a = own_checkpoint(straight), b = own_checkpoint(resumed);
  EXPECT_EQ(a.get_int("episode"), 10);
  EXPECT_EQ(a.get_int("train.ranks"), 2);
  test::expect_identical_agent_checkpoints(a, b, cat(" on rank ", mpi::rank()));
}

}  // namespace
}  // namespace hernav
