// The thread count never changes a training run: the same episodes and updates on one OpenMP
// thread and on two give the same checkpoint, bit for bit (nn/gemm.hpp cuts its blocks the same
// way whatever the threads; the update's two forward passes run side by side or one after the
// other). So `threads` is a speed setting only, and can change when a run resumes.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "hernav/core/run_files.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/nn/precision.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/trainer.hpp"
#include "../support/scoped_threads.hpp"
#include "rl_test_support.hpp"

namespace hernav {
namespace {

void expect_same_bits_on_one_thread_or_two(nn::Precision precision, const std::string& tag) {
  // One thread; two; two with adapt_threads moving each phase between two and one.
  test::TinyAgentSetup one("threads_one" + tag), two("threads_two" + tag), adapted("threads_adapted" + tag);
  const std::pair<test::TinyAgentSetup*, int> runs[] = {{&one, 1}, {&two, 2}, {&adapted, 2}};
  for (const auto& [s, threads] : runs) {
    s->rl.train.episodes = 12;
    s->rl.train.warmup_transitions = 50;
    s->rl.train.updates_per_episode = 4;
    const test::ScopedThreads scoped(threads, s == &adapted);
    rl::train_agent(s->sim, s->task, s->rl, s->run_dir, 5, 0, precision);
  }
  const auto a = nn::Checkpoint::load(RunFiles(one.run_dir).agent_latest());
  ASSERT_GT(a.get_int("learner.updates"), 0);
  for (const auto* s : {&two, &adapted})
    test::expect_identical_agent_checkpoints(a, nn::Checkpoint::load(RunFiles(s->run_dir).agent_latest()),
                                             " (" + s->run_dir.filename().string() + ")");
}

TEST(ThreadCount, TrainingGivesTheSameBitsOnOneThreadOrTwo) { expect_same_bits_on_one_thread_or_two(nn::Precision::fp32, ""); }

// In bf16 the Q-network's products are oneDNN matmuls, made for the thread count of the moment;
// on the update's shapes none splits a sum, so the rule holds there too.
TEST(ThreadCount, Bf16TrainingGivesTheSameBitsOnOneThreadOrTwo) {
  if (!nn::cpu_has_bf16()) GTEST_SKIP() << "this CPU (" << nn::cpu_isa() << ") has no bf16 instructions";
  expect_same_bits_on_one_thread_or_two(nn::Precision::bf16, "_bf16");
}

}  // namespace
}  // namespace hernav
