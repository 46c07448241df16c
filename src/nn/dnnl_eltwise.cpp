#include "dnnl_eltwise.hpp"

#include <unordered_map>
#include <vector>

#include "dnnl_engine.hpp"
#include "hernav/core/error.hpp"

namespace hernav::nn {

using dnnl::algorithm;
using dnnl::memory;

namespace {

// The per-channel vector of an (N, C, H, W) tensor, broadcast over N, H and W.
memory::desc per_channel(const Shape& s) {
  return memory::desc({1, s[1], 1, 1}, memory::data_type::f32, memory::format_tag::nchw);
}

void check_same(const char* what, const Shape& a, const Shape& b) {
  if (a != b) fail(what, ": shapes ", a.str(), " and ", b.str(), " differ");
}

}  // namespace

template <class A>
void add_bias_in_place(Nhwc<A>& y, const float* bias, std::optional<float> slope, const Nhwc<A>* skip) {
  if (skip) check_same("oneDNN residual sum", y.shape(), skip->shape());
  const memory::desc data = nhwc_activation<A>(y.shape()), channels = per_channel(y.shape());
  dnnl::post_ops ops;
  if (slope) ops.append_eltwise(1.0f, algorithm::eltwise_relu, *slope, 0.0f);
  if (skip) ops.append_binary(algorithm::binary_add, data);
  dnnl::primitive_attr attr;
  attr.set_post_ops(ops);
  const dnnl::binary::primitive_desc pd(dnnl::binary::desc(algorithm::binary_add, data, channels, data), attr,
                                        dnnl_engine());
  memory y_memory = memory_of(data, y.data());
  std::unordered_map<int, memory> args{
      {DNNL_ARG_SRC_0, y_memory}, {DNNL_ARG_SRC_1, memory_of(channels, bias)}, {DNNL_ARG_DST, y_memory}};
  if (skip)
    args.insert({DNNL_ARG_ATTR_MULTIPLE_POST_OP(slope ? 1 : 0) | DNNL_ARG_SRC_1, memory_of(data, skip->data())});
  dnnl::binary(pd).execute(dnnl_stream(), args);
  dnnl_stream().wait();
}

template <class A>
void leaky_relu_backward(const Nhwc<A>& y, Nhwc<A>& d, float slope, const Nhwc<A>* add) {
  check_same("oneDNN LeakyReLU gradient", y.shape(), d.shape());
  const memory::desc data = nhwc_activation<A>(y.shape());
  memory d_memory = memory_of(data, d.data());
  if (add) {
    check_same("oneDNN gradient sum", d.shape(), add->shape());
    const dnnl::binary::primitive_desc sum(dnnl::binary::desc(algorithm::binary_add, data, data, data), dnnl_engine());
    dnnl::binary(sum).execute(dnnl_stream(),
                              {{DNNL_ARG_SRC_0, d_memory}, {DNNL_ARG_SRC_1, memory_of(data, add->data())},
                               {DNNL_ARG_DST, d_memory}});
  }
  // relu_use_dst_for_bwd: the derivative from the output's sign (1 where it is positive, the
  // slope elsewhere), so the input need not be kept.
  const dnnl::eltwise_forward::primitive_desc hint(
      dnnl::eltwise_forward::desc(dnnl::prop_kind::forward_training, algorithm::eltwise_relu_use_dst_for_bwd, data,
                                  slope, 0.0f),
      dnnl_engine());
  const dnnl::eltwise_backward::primitive_desc pd(
      dnnl::eltwise_backward::desc(algorithm::eltwise_relu_use_dst_for_bwd, data, data, slope, 0.0f), dnnl_engine(),
      hint);
  dnnl::eltwise_backward(pd).execute(dnnl_stream(), {{DNNL_ARG_DST, memory_of(data, y.data())},
                                                     {DNNL_ARG_DIFF_DST, d_memory},
                                                     {DNNL_ARG_DIFF_SRC, d_memory}});
  dnnl_stream().wait();
}

template <class A>
void add_channel_sums(const Nhwc<A>& d, float* sums) {
  // By hand: oneDNN 2.6 runs this reduction on its reference kernel (ten times a convolution's
  // time). Fixed chunks of pixels summed in a fixed order, so no thread count changes the result.
  const long channels = d.dim(1), pixels = static_cast<long>(d.size()) / channels;
  constexpr long chunks = 64;
  std::vector<float> partial(static_cast<std::size_t>(chunks * channels), 0.0f);
  const A* data = d.data();
#pragma omp parallel for schedule(static) if (d.size() > 1 << 16)
  for (long k = 0; k < chunks; ++k) {
    float* out = partial.data() + k * channels;
    for (long p = pixels * k / chunks; p < pixels * (k + 1) / chunks; ++p) {
      const A* pixel = data + p * channels;
      for (long c = 0; c < channels; ++c) out[c] += static_cast<float>(pixel[c]);
    }
  }
  for (long k = 0; k < chunks; ++k)
    for (long c = 0; c < channels; ++c) sums[c] += partial[static_cast<std::size_t>(k * channels + c)];
}

template void add_bias_in_place(Nhwc<bfloat16>&, const float*, std::optional<float>, const Nhwc<bfloat16>*);
template void add_bias_in_place(Nhwc<float>&, const float*, std::optional<float>, const Nhwc<float>*);
template void leaky_relu_backward(const Nhwc<bfloat16>&, Nhwc<bfloat16>&, float, const Nhwc<bfloat16>*);
template void leaky_relu_backward(const Nhwc<float>&, Nhwc<float>&, float, const Nhwc<float>*);
template void add_channel_sums(const Nhwc<bfloat16>&, float*);
template void add_channel_sums(const Nhwc<float>&, float*);

}  // namespace hernav::nn
