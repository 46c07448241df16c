// What every oneDNN primitive of nn shares: the CPU engine, the stream, and the memory
// descriptors of the tensors it reads and writes. Private to nn: no other module sees oneDNN.
#pragma once
#include <oneapi/dnnl/dnnl.hpp>

#include <type_traits>

#include "hernav/nn/nhwc.hpp"

namespace hernav::nn {

dnnl::engine& dnnl_engine();
dnnl::stream& dnnl_stream();  // the calling thread's

// (N, C, H, W) as oneDNN dims.
dnnl::memory::dims dnnl_dims(const Shape& s);
// oneDNN's name for an element type of the oneDNN path: bfloat16 or float.
template <class A>
constexpr dnnl::memory::data_type dnnl_type() {
  static_assert(std::is_same_v<A, bfloat16> || std::is_same_v<A, float>, "the oneDNN path runs bf16 or fp32");
  return std::is_same_v<A, bfloat16> ? dnnl::memory::data_type::bf16 : dnnl::memory::data_type::f32;
}
// An activation of the oneDNN path (nn/nhwc.hpp: NHWC order), and an fp32 one in NCHW order.
template <class A>
dnnl::memory::desc nhwc_activation(const Shape& s) {
  return dnnl::memory::desc(dnnl_dims(s), dnnl_type<A>(), dnnl::memory::format_tag::nhwc);
}
dnnl::memory::desc fp32_nchw(const Shape& s);

// The threads a primitive made now would plan for: one inside an OpenMP parallel region (where
// oneDNN runs serially, as in the update's two side-by-side forward passes), else the count.
int dnnl_threads();

// A oneDNN memory over a tensor's storage (no copy).
dnnl::memory memory_of(const dnnl::memory::desc& desc, const void* data);

// Scratch memory for a primitive made with scratchpad_mode::user: the calling thread's one
// buffer, grown to the largest asked for. One buffer serves every primitive a thread runs (they
// run one after another), so the autoencoder's layers no longer hold one each (~120 MB at 256²),
// and two threads may still run one primitive at once (the update's two forward passes do).
dnnl::memory thread_scratchpad(const dnnl::memory::desc& desc);

}  // namespace hernav::nn
