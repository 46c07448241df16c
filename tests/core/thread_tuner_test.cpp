// The tuner runs a phase on the faster of `most` threads and one, from the timings it is given,
// and times the other count again once its recheck interval of the phase's time has passed.
#include "hernav/core/thread_tuner.hpp"

#include <gtest/gtest.h>

namespace hernav {
namespace {

TEST(ThreadTuner, TimesBothCountsThenKeepsTheFaster) {
  ThreadTuner tuner(2, 10.0);
  ASSERT_EQ(tuner.next(), 2);
  tuner.record(2, 1.0, 100);  // 10 ms per unit on two threads
  ASSERT_EQ(tuner.next(), 1);
  tuner.record(1, 1.6, 100);  // one thread slower: back to two, and staying there
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(tuner.next(), 2) << i;
    tuner.record(2, 1.0, 100);
  }
}

// Runs the phase for `seconds` of its time, each run's time given by `cost(threads)`; returns
// the share of runs made on one thread.
template <class Cost>
double share_on_one_thread(ThreadTuner& tuner, double seconds, Cost cost) {
  int runs = 0, on_one = 0;
  for (double clock = 0; clock < seconds; ++runs) {
    const int threads = tuner.next();
    const double t = cost(threads);
    tuner.record(threads, t, 100);
    clock += t;
    on_one += threads == 1;
  }
  return double(on_one) / runs;
}

TEST(ThreadTuner, FollowsALoadThatComesAndGoes) {
  // Runs of about 0.1 s (an episode's updates), rechecks every 10 s of them.
  ThreadTuner tuner(4, 10.0);
  // Idle: one thread 3x slower than four.
  EXPECT_LT(share_on_one_thread(tuner, 100, [](int t) { return t == 1 ? 0.3 : 0.1; }), 0.02);
  // Another process takes a core: four threads become 5x slower than they were.
  EXPECT_GT(share_on_one_thread(tuner, 100, [](int t) { return t == 1 ? 0.3 : 0.5; }), 0.95);
  // The load gone, the four win again.
  EXPECT_LT(share_on_one_thread(tuner, 100, [](int t) { return t == 1 ? 0.3 : 0.1; }), 0.1);
}

TEST(ThreadTuner, AClearWinIsNeededToDropToOneThread) {
  ThreadTuner tuner(2, 10.0);
  tuner.record(2, 1.0, 100);
  tuner.record(1, 0.95, 100);  // 5 % faster: within the margin, the threads stay
  EXPECT_EQ(tuner.next(), 2);
}

TEST(ThreadTuner, OneThreadAtMostIsOneThreadAlways) {
  ThreadTuner tuner(1, 0.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(tuner.next(), 1);
    tuner.record(1, 1.0, 10);
  }
}

}  // namespace
}  // namespace hernav
