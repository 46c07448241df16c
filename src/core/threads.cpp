#include "hernav/core/threads.hpp"

#include <omp.h>

namespace hernav {

int set_thread_count(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
  return omp_get_max_threads();
}

}  // namespace hernav
