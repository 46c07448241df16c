#include "hernav/nn/nhwc.hpp"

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

template <class A>
void to_nhwc(const Tensor<float>& nchw, Nhwc<A>& nhwc) {
  nhwc.resize(nchw.shape());
  reorder(fp32_nchw(nchw.shape()), nchw.data(), nhwc_activation<A>(nchw.shape()), nhwc.data());
}

template <class A>
void to_nchw(const Nhwc<A>& nhwc, Tensor<float>& nchw) {
  nchw.resize(nhwc.shape());
  reorder(nhwc_activation<A>(nhwc.shape()), nhwc.data(), fp32_nchw(nhwc.shape()), nchw.data());
}

template <class A>
Nhwc<A>& GradientBuffers<A>::spare(const Nhwc<A>* busy, const Nhwc<A>* also_busy) {
  for (Nhwc<A>& b : buffers_)
    if (&b != busy && &b != also_busy) return b;
  fail("gradient buffers: none spare");  // unreachable: three buffers, at most two busy
}

template void to_nhwc(const Tensor<float>&, Nhwc<bfloat16>&);
template void to_nhwc(const Tensor<float>&, Nhwc<float>&);
template void to_nchw(const Nhwc<bfloat16>&, Tensor<float>&);
template void to_nchw(const Nhwc<float>&, Tensor<float>&);
template class GradientBuffers<bfloat16>;
template class GradientBuffers<float>;

}  // namespace hernav::nn
