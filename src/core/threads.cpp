#include "hernav/core/threads.hpp"

#include <atomic>
#include <omp.h>

namespace hernav {

namespace {
std::atomic<bool> adapt_threads{false};
}  // namespace

int set_thread_count(int threads, bool adapt) {
  if (threads > 0) omp_set_num_threads(threads);
  adapt_threads = adapt;
  return omp_get_max_threads();
}

bool threads_adapt() { return adapt_threads; }

}  // namespace hernav
