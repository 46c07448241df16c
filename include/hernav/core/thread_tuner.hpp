// How many OpenMP threads a repeated phase of work (the agent's updates after each episode, its
// episodes, the autoencoder's steps) runs on: `most` or one, whichever timed faster. On an idle machine that is `most`.
// When other processes keep a core busy, the threads of every small parallel region wait on a
// descheduled partner and one thread is several times faster (experiments/parallel-training/:
// 35-95 against 260 updates/s with one busy core of two). The count not in use is timed again, for one run of the
// phase, once `recheck_s` seconds of the phase have passed and 50 times its last run's time (so
// rechecks cost at most a few per cent). Only for work whose results do not depend on the
// thread count, which then stays a matter of speed.
#pragma once
#include <chrono>

#include <omp.h>

namespace hernav {

class ThreadTuner {
 public:
  explicit ThreadTuner(int most, double recheck_s = 20.0);
  // Leaves OpenMP's thread count as it found it.
  ~ThreadTuner();
  ThreadTuner(const ThreadTuner&) = delete;
  ThreadTuner& operator=(const ThreadTuner&) = delete;

  // The thread count for the next run of the phase.
  int next() const;
  // The run of the phase on `threads` took `seconds` for `units` of work (updates, steps).
  void record(int threads, double seconds, double units);

  // Runs `work` (returning its units of work) on next()'s threads and records its time.
  template <class Work>
  void run(Work&& work) {
    const int threads = use_next();
    const auto began = std::chrono::steady_clock::now();
    const double units = work();
    record(threads, std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(), units);
  }
  // Sets next()'s thread count for work like the phase's that is not timed (the agent's
  // evaluations run like its episodes) and returns it. With one thread at most it leaves
  // OpenMP's thread count alone.
  int use_next();

 private:
  struct Timing {
    double per_unit = -1;  // seconds per unit; < 0: not timed yet
    double seconds = 0;    // of its last run
    double at = 0;         // the phase clock when it was timed
  };
  Timing& timing(int threads) { return threads == 1 ? one_ : many_; }
  int best() const;

  int most_;
  double recheck_s_;
  int found_;          // OpenMP's thread count when the tuner was made
  bool set_ = false;   // whether the tuner has changed it
  double clock_ = 0;   // seconds of the phase run so far
  Timing one_, many_;
};

// The tuner of one phase of a training loop: between OpenMP's thread count and one when the
// run's config allows it (core/threads.hpp), else inert. (Returned by value without a copy.)
ThreadTuner phase_tuner();

}  // namespace hernav
