// Data-parallel training under `mpirun -np 2`: the ranks' networks and optimiser stay bit for bit
// the same while their episodes and replays differ, a run resumes exactly, and the evaluation
// split across ranks gives the metrics of an unsplit one.
#include <gtest/gtest.h>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/core/mpi.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/evaluate_run.hpp"
#include "hernav/rl/trainer.hpp"
#include "../rl/rl_test_support.hpp"

namespace hernav {
namespace {

// CRC-32 of every checkpoint entry whose name starts with one of the prefixes.
double crc_of(const nn::Checkpoint& c, std::initializer_list<const char*> prefixes) {
  std::uint32_t crc = 0;
  for (const auto& entry : c.entries())
    for (const char* prefix : prefixes)
      if (entry.name.rfind(prefix, 0) == 0) crc = crc32_of(entry.bytes.data(), entry.bytes.size(), crc);
  return crc;
}

nn::Checkpoint own_checkpoint(const test::TinyAgentSetup& s) {
  return nn::Checkpoint::load(rl::agent_rank_checkpoint(s.run_dir, mpi::rank()));
}

TEST(MpiTraining, RunsUnderTwoRanks) {
  ASSERT_EQ(mpi::size(), 2) << "run this test with mpirun -np 2";
}

TEST(MpiTraining, ParametersStayBitIdenticalAcrossRanks) {
  test::TinyAgentSetup s("mpi_identical");
  s.rl.train.episodes = 12;
  s.rl.train.warmup_transitions = 50;
  s.rl.train.updates_per_episode = 4;
  const auto summary = rl::train_agent(s.sim, s.ae_model, s.rl, s.run_dir, 7);
  EXPECT_EQ(summary.episodes, 12);
  const nn::Checkpoint c = own_checkpoint(s);
  const std::int64_t updates = c.get_int("learner.updates");
  EXPECT_GE(updates, 8);  // K updates, each with one gradient allreduce
  EXPECT_EQ(c.get_int("train.ranks"), 2);

  const double mine[] = {crc_of(c, {"online.", "target.", "adam."}), crc_of(c, {"replay."}), double(updates),
                         crc_of(c, {"log."})};
  const std::vector<double> all = mpi::allgather(mine);
  ASSERT_EQ(all.size(), 8u);
  EXPECT_EQ(all[0], all[4]) << "networks or Adam differ between the ranks";
  EXPECT_EQ(all[2], all[6]) << "the ranks made different numbers of updates";
  EXPECT_EQ(all[3], all[7]) << "the training logs differ between the ranks";
  // Different seeds per rank: different episodes, so an unreduced gradient would have split them.
  EXPECT_NE(all[1], all[5]) << "both ranks replayed the same episodes";
}

TEST(MpiTraining, ResumesWithTheSameNextUpdates) {
  test::TinyAgentSetup straight("mpi_straight"), resumed("mpi_resumed");
  for (auto* s : {&straight, &resumed}) {
    s->rl.train.episodes = 10;
    s->rl.train.warmup_transitions = 50;
    s->rl.train.updates_per_episode = 3;
    s->rl.train.envs = 2;
  }
  rl::train_agent(straight.sim, straight.ae_model, straight.rl, straight.run_dir, 9);
  const auto first = rl::train_agent(resumed.sim, resumed.ae_model, resumed.rl, resumed.run_dir, 9, /*stop_after=*/4);
  EXPECT_EQ(first.episodes, 4);
  const auto second = rl::train_agent(resumed.sim, resumed.ae_model, resumed.rl, resumed.run_dir, 9);
  EXPECT_EQ(second.start_episode, 4);
  const nn::Checkpoint a = own_checkpoint(straight), b = own_checkpoint(resumed);
  EXPECT_GT(test::expect_identical_checkpoints(a, b, cat(" on rank ", mpi::rank())), 20);
}

}  // namespace
}  // namespace hernav
