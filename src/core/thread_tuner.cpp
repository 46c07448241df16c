#include "hernav/core/thread_tuner.hpp"

#include <algorithm>

#include "hernav/core/threads.hpp"

namespace hernav {

namespace {
// One thread is chosen only when clearly faster: on an idle machine the two are far apart, and
// a close call is better left to the threads.
constexpr double kOneThreadMargin = 0.9;
// A recheck waits for this many times its last run's time, at least.
constexpr double kRecheckRuns = 50;
// Weight of a new timing of the count in use (its runs are many; one of them may be noisy).
constexpr double kNewTiming = 0.3;
}  // namespace

ThreadTuner::ThreadTuner(int most, double recheck_s)
    : most_(std::max(1, most)), recheck_s_(recheck_s), found_(omp_get_max_threads()) {}

ThreadTuner::~ThreadTuner() {
  if (set_) omp_set_num_threads(found_);
}

int ThreadTuner::use_next() {
  const int threads = next();
  if (most_ > 1) {
    omp_set_num_threads(threads);
    set_ = true;
  }
  return threads;
}

int ThreadTuner::best() const {
  return one_.per_unit < kOneThreadMargin * many_.per_unit ? 1 : most_;
}

int ThreadTuner::next() const {
  if (most_ == 1) return 1;
  if (many_.per_unit < 0) return most_;
  if (one_.per_unit < 0) return 1;
  const int in_use = best(), other = in_use == 1 ? most_ : 1;
  const Timing& t = other == 1 ? one_ : many_;
  return clock_ - t.at >= std::max(recheck_s_, kRecheckRuns * t.seconds) ? other : in_use;
}

void ThreadTuner::record(int threads, double seconds, double units) {
  clock_ += seconds;
  if (units <= 0 || most_ == 1) return;
  const double per_unit = seconds / units;
  // The count in use is smoothed; a recheck of the other replaces its old timing outright.
  const bool in_use = one_.per_unit >= 0 && many_.per_unit >= 0 && (threads == 1) == (best() == 1);
  Timing& t = timing(threads);
  t.per_unit = in_use ? (1 - kNewTiming) * t.per_unit + kNewTiming * per_unit : per_unit;
  t.seconds = seconds;
  t.at = clock_;
}

ThreadTuner phase_tuner() { return ThreadTuner(threads_adapt() ? omp_get_max_threads() : 1); }

}  // namespace hernav
