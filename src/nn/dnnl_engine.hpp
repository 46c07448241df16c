// What every oneDNN primitive of nn shares: the CPU engine, the stream, and the memory
// descriptors of the tensors it reads and writes. Private to nn: no other module sees oneDNN.
#pragma once
#include <oneapi/dnnl/dnnl.hpp>

#include "hernav/nn/bf16.hpp"

namespace hernav::nn {

dnnl::engine& dnnl_engine();
dnnl::stream& dnnl_stream();  // the calling thread's

// (N, C, H, W) as oneDNN dims.
dnnl::memory::dims dnnl_dims(const Shape& s);
// A bf16 activation (nn/bf16.hpp: NHWC order) and an fp32 one in NCHW order.
dnnl::memory::desc bf16_activation(const Shape& s);
dnnl::memory::desc fp32_nchw(const Shape& s);

// The threads a primitive made now would plan for: one inside an OpenMP parallel region (where
// oneDNN runs serially, as in the update's two side-by-side forward passes), else the count.
int dnnl_threads();

// A oneDNN memory over a tensor's storage (no copy).
dnnl::memory memory_of(const dnnl::memory::desc& desc, const void* data);

}  // namespace hernav::nn
