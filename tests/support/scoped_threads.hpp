// OpenMP's thread count for one scope: ctest runs every test with OMP_NUM_THREADS=1
// (tests/CMakeLists.txt), so a test of a threaded path asks for its threads here.
#pragma once
#include <omp.h>

namespace hernav::test {

class ScopedThreads {
 public:
  explicit ScopedThreads(int threads) : previous_(omp_get_max_threads()) { omp_set_num_threads(threads); }
  ~ScopedThreads() { omp_set_num_threads(previous_); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int previous_;
};

}  // namespace hernav::test
