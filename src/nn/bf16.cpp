#include "hernav/nn/bf16.hpp"

#include <algorithm>

#include "dnnl_engine.hpp"
#include "hernav/core/error.hpp"

namespace hernav::nn {

namespace {

// One reorder; oneDNN's primitive cache makes making it again for the same shapes cheap.
void reorder(const dnnl::memory::desc& from, const void* src, const dnnl::memory::desc& to, void* dst) {
  dnnl::memory in = memory_of(from, src), out = memory_of(to, dst);
  dnnl::reorder(in, out).execute(dnnl_stream(), in, out);
  dnnl_stream().wait();
}

}  // namespace

void to_bf16(const Tensor<float>& nchw, Tensor<bfloat16>& nhwc) {
  nhwc.resize(nchw.shape());
  reorder(fp32_nchw(nchw.shape()), nchw.data(), bf16_activation(nchw.shape()), nhwc.data());
}

void to_fp32(const Tensor<bfloat16>& nhwc, Tensor<float>& nchw) {
  nchw.resize(nhwc.shape());
  reorder(bf16_activation(nhwc.shape()), nhwc.data(), fp32_nchw(nhwc.shape()), nchw.data());
}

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

Tensor<bfloat16>& GradientBuffers::spare(const Tensor<bfloat16>* busy, const Tensor<bfloat16>* also_busy) {
  for (Tensor<bfloat16>& b : buffers_)
    if (&b != busy && &b != also_busy) return b;
  fail("gradient buffers: none spare");  // unreachable: three buffers, at most two busy
}

}  // namespace hernav::nn
