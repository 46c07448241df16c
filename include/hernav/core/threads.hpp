// Worker threads for OpenMP kernels: the config's `threads:`, else OMP_NUM_THREADS, else all
// cores; and whether the training loops may run their repeated work on one thread while that is
// faster (the config's `adapt_threads:`, core/thread_tuner.hpp).
#pragma once

namespace hernav {

// Applies `threads` (0 means: leave OpenMP's own choice) and `adapt`; returns the count in force.
int set_thread_count(int threads, bool adapt = false);

// Whether the training loops adapt their thread count (false until set_thread_count says so).
bool threads_adapt();

}  // namespace hernav
