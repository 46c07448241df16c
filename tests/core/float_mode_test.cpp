// Subnormal floats are flushed to zero on the main thread, on OpenMP's workers and on threads
// started later: the mode this program started in (tests/support/float_mode_init.cpp, as
// hernav's main() does: core/float_mode.hpp), not one this test sets.
#include <gtest/gtest.h>

#include <limits>
#include <omp.h>
#include <thread>
#include <vector>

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
  EXPECT_TRUE(flushes());
  // Four workers whatever OMP_NUM_THREADS says (ctest sets it to 1).
  constexpr int kWorkers = 4;
  std::vector<int> worker_flushes(kWorkers, 0);
#pragma omp parallel num_threads(kWorkers)
  worker_flushes[static_cast<std::size_t>(omp_get_thread_num())] = flushes() ? 1 : 0;
  for (const int f : worker_flushes) EXPECT_EQ(f, 1);
  bool later = false;
  std::thread([&] { later = flushes(); }).join();
  EXPECT_TRUE(later);
}

}  // namespace
}  // namespace hernav
