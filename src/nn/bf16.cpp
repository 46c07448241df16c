#include "hernav/nn/bf16.hpp"

#include <algorithm>

namespace hernav::nn {

void round_to_bf16(const float* from, bfloat16* to, std::size_t n) {
  // Eigen's vectorised cast (AVX-512 where the build has it), in parallel when it is worth it.
  const auto count = static_cast<Eigen::Index>(n);
  constexpr Eigen::Index kChunk = 1 << 16;
#pragma omp parallel for schedule(static) if (count > 4 * kChunk)
  for (Eigen::Index i = 0; i < count; i += kChunk) {
    const Eigen::Index len = std::min(kChunk, count - i);
    Eigen::Map<Eigen::Array<bfloat16, Eigen::Dynamic, 1>>(to + i, len) =
        Eigen::Map<const Eigen::ArrayXf>(from + i, len).cast<bfloat16>();
  }
}

}  // namespace hernav::nn
