// Worker threads for OpenMP kernels: the config's `threads:`, else OMP_NUM_THREADS, else all cores.
#pragma once

namespace hernav {

// Applies `threads` (0 means: leave OpenMP's own choice) and returns the count in force.
int set_thread_count(int threads);

}  // namespace hernav
