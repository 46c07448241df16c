// OpenMP's thread count, and whether the training loops adapt it (core/threads.hpp), for one
// scope: ctest runs every test with OMP_NUM_THREADS=1 (tests/CMakeLists.txt), so a test of a
// threaded path asks for its threads here.
#pragma once
#include <omp.h>

#include "hernav/core/threads.hpp"

namespace hernav::test {

class ScopedThreads {
 public:
  explicit ScopedThreads(int threads, bool adapt = false)
      : previous_(omp_get_max_threads()), previous_adapt_(threads_adapt()) {
    set_thread_count(threads, adapt);
  }
  ~ScopedThreads() { set_thread_count(previous_, previous_adapt_); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int previous_;
  bool previous_adapt_;
};

}  // namespace hernav::test
