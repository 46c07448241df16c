// Elementwise passes over a model's parameters (Adam, clipping, clearing), cut into fixed chunks
// (a multiple of 16 floats) and spread over the OpenMP threads when there are enough elements.
// Each element takes the same vector or scalar path whatever the thread count, so no result
// depends on it.
#pragma once
#include <algorithm>

namespace hernav::nn {

constexpr long kParamChunk = 1 << 15;

// f(lo, len) for each chunk [lo, lo + len) of [0, n); in parallel when n > parallel_above.
template <class F>
void for_each_chunk(long n, long parallel_above, F&& f) {
  const long chunks = (n + kParamChunk - 1) / kParamChunk;
#pragma omp parallel for schedule(static) if (n > parallel_above)
  for (long c = 0; c < chunks; ++c) {
    const long lo = c * kParamChunk;
    f(lo, std::min(n, lo + kParamChunk) - lo);
  }
}

}  // namespace hernav::nn
