// Subnormal floats are flushed to zero on the main thread, on OpenMP's workers and on threads
// started later (the mode every test program and hernav's main() set: core/float_mode.hpp).
#include <gtest/gtest.h>

#include <limits>
#include <omp.h>
#include <thread>
#include <vector>

#include "hernav/core/float_mode.hpp"

namespace hernav {
namespace {

// A product whose exact value is subnormal, and a subnormal input: both read as 0 when flushed.
bool flushes() {
  volatile float tiny = 1e-30f, scale = 1e-10f;
  volatile float subnormal = std::numeric_limits<float>::denorm_min();
  const float product = tiny * scale;
  const float passed_through = subnormal * 1.0f;
  return product == 0.0f && passed_through == 0.0f;
}

TEST(FloatMode, SubnormalsAreFlushedOnEveryThread) {
  flush_subnormals_to_zero();
  EXPECT_TRUE(flushes());
  std::vector<int> worker_flushes(static_cast<std::size_t>(omp_get_max_threads()), -1);
#pragma omp parallel
  worker_flushes[static_cast<std::size_t>(omp_get_thread_num())] = flushes() ? 1 : 0;
  for (const int f : worker_flushes) EXPECT_NE(f, 0);
  bool later = false;
  std::thread([&] { later = flushes(); }).join();
  EXPECT_TRUE(later);
}

}  // namespace
}  // namespace hernav
