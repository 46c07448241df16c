#include "dnnl_conv.hpp"

#include <unordered_map>

#include "dnnl_eltwise.hpp"
#include "dnnl_engine.hpp"
#include "hernav/core/error.hpp"

namespace hernav::nn {

namespace {

// Each 3x3 kernel of an (in, out, 3, 3) buffer turned by 180 degrees: its 9 taps reversed.
void turn_kernels(const float* from, float* to, std::size_t size) {
  for (std::size_t k = 0; k < size; k += 9)
    for (int t = 0; t < 9; ++t) to[k + t] = from[k + 8 - t];
}

}  // namespace

using dnnl::algorithm;
using dnnl::memory;
using dnnl::prop_kind;
using dt = memory::data_type;
using tag = memory::format_tag;

template <class A>
DnnlConv<A>::DnnlConv(Kind kind, const Shape& input, int out_channels, int stride, const Epilogue<A>& epilogue)
    : kind_(kind),
      input_(input),
      threads_(dnnl_threads()),
      slope_(epilogue.leaky_slope),
      has_skip_(epilogue.skip != nullptr) {
  // A transposed convolution runs as the convolution it is the adjoint of (oneDNN's own
  // deconvolutions were 2-4x slower on our shapes): that convolution maps our output (the large
  // side) to our input, and torch's (in, out, 3, 3) weights are its (out, in, 3, 3) ones.
  const bool deconv = kind == Kind::deconv;
  if (kind == Kind::flipped && stride != 1) fail("oneDNN transposed convolution: only stride 1 runs flipped");
  const int batch = input[0], in_channels = input[1], in_height = input[2], in_width = input[3];
  const int large_channels = deconv ? out_channels : in_channels, small_channels = deconv ? in_channels : out_channels;
  const int large_height = deconv ? in_height * stride : in_height, large_width = deconv ? in_width * stride : in_width;
  const int small_height = (large_height - 1) / stride + 1, small_width = (large_width - 1) / stride + 1;
  large_ = nhwc_activation<A>({batch, large_channels, large_height, large_width});
  small_ = nhwc_activation<A>({batch, small_channels, small_height, small_width});
  const memory::dims weight_dims{small_channels, large_channels, 3, 3};
  // A flipped layer's turned (in, out, 3, 3) kernels are the convolution's (out, in) ones stored
  // in iohw order.
  user_weights_ = memory::desc(weight_dims, dt::f32, kind == Kind::flipped ? tag::iohw : tag::oihw);
  if (kind == Kind::flipped) {
    turned_.resize(user_weights_.get_size() / sizeof(float));
    turned_grad_.resize(turned_.size());
  }
  const memory::desc any_weights(weight_dims, dnnl_type<A>(), tag::any), any_diff_weights(weight_dims, dt::f32, tag::any);
  bias_ = memory::desc({small_channels}, dt::f32, tag::x);
  const memory::desc& bias_desc = bias_;
  const memory::dims strides{stride, stride}, pad{1, 1};
  dnnl::engine& engine = dnnl_engine();
  // A convolution's bias, LeakyReLU and residual sum ride on its forward primitive's output
  // pass; a transposed one's forward (a backward data primitive) takes none, so add_bias_in_place
  // applies them after it.
  // Every primitive's scratch memory is the calling thread's (thread_scratchpad).
  dnnl::primitive_attr attr, plain;
  attr.set_scratchpad_mode(dnnl::scratchpad_mode::user);
  plain.set_scratchpad_mode(dnnl::scratchpad_mode::user);
  if (!deconv) {
    dnnl::post_ops ops;
    if (epilogue.leaky_slope) ops.append_eltwise(1.0f, algorithm::eltwise_relu, *epilogue.leaky_slope, 0.0f);
    if (epilogue.skip) ops.append_binary(algorithm::binary_add, small_);
    attr.set_post_ops(ops);
  }
  using namespace dnnl;
  // The convolution large -> small: forward, backward data (small -> large), backward weights.
  const convolution_forward::primitive_desc f =
      deconv ? convolution_forward::primitive_desc(
                   convolution_forward::desc(prop_kind::forward_training, algorithm::convolution_direct, large_,
                                             any_weights, small_, strides, pad, pad),
                   plain, engine)
             : convolution_forward::primitive_desc(
                   convolution_forward::desc(prop_kind::forward_training, algorithm::convolution_direct, large_,
                                             any_weights, bias_desc, small_, strides, pad, pad),
                   attr, engine);
  const convolution_backward_data::primitive_desc d(
      convolution_backward_data::desc(algorithm::convolution_direct, large_, any_weights, small_, strides, pad, pad),
      plain, engine, f);
  const convolution_backward_weights::primitive_desc w =
      deconv ? convolution_backward_weights::primitive_desc(
                   convolution_backward_weights::desc(algorithm::convolution_direct, large_, any_diff_weights, small_,
                                                      strides, pad, pad),
                   plain, engine, f)
             : convolution_backward_weights::primitive_desc(
                   convolution_backward_weights::desc(algorithm::convolution_direct, large_, any_diff_weights,
                                                      bias_desc, small_, strides, pad, pad),
                   plain, engine, f);
  // Which primitive plays which part of this layer: a convolution's forward is `f` and its
  // backward data `d`; a transposed one's the other way round.
  forward_ = deconv ? primitive(convolution_backward_data(d)) : primitive(convolution_forward(f));
  backward_data_ = deconv ? primitive(convolution_forward(f)) : primitive(convolution_backward_data(d));
  backward_weights_ = convolution_backward_weights(w);
  forward_scratch_ = deconv ? d.scratchpad_desc() : f.scratchpad_desc();
  backward_data_scratch_ = deconv ? f.scratchpad_desc() : d.scratchpad_desc();
  backward_weights_scratch_ = w.scratchpad_desc();
  const memory::desc forward_weights = deconv ? d.weights_desc() : f.weights_desc();
  const memory::desc data_weights = deconv ? f.weights_desc() : d.weights_desc();
  const memory user(user_weights_, engine, DNNL_MEMORY_NONE);
  weights_ = memory(forward_weights, engine);
  to_weights_ = dnnl::reorder(user, weights_);
  reorder_data_weights_ = data_weights != forward_weights;
  data_weights_ = reorder_data_weights_ ? memory(data_weights, engine) : weights_;
  if (reorder_data_weights_) to_data_weights_ = dnnl::reorder(user, data_weights_);
  // The gradient is added to the caller's buffer by the reorder out of the primitive's layout (a
  // flipped layer's is written to turned_grad_ and added as it is turned back).
  diff_weights_ = memory(w.diff_weights_desc(), engine);
  dnnl::primitive_attr add;
  if (kind != Kind::flipped) {
    dnnl::post_ops accumulate;
    accumulate.append_sum(1.0f);
    add.set_post_ops(accumulate);
  }
  add_weight_grad_ = dnnl::reorder(dnnl::reorder::primitive_desc(diff_weights_, user, add));
  if (!deconv) diff_bias_ = memory(bias_desc, engine);
}

template <class A>
bool DnnlConv<A>::fits_shape(const Shape& input, const Epilogue<A>& epilogue) const {
  return input == input_ && epilogue.leaky_slope == slope_ && (epilogue.skip != nullptr) == has_skip_;
}

template <class A>
bool DnnlConv<A>::fits(const Shape& input, const Epilogue<A>& epilogue) const {
  return fits_shape(input, epilogue) && threads_ == dnnl_threads();
}

template <class A>
void DnnlConv<A>::forward(const Nhwc<A>& x, const float* weights, const float* bias, Nhwc<A>& y,
                          const Nhwc<A>* skip) {
  if ((skip != nullptr) != has_skip_)
    fail("oneDNN convolution: made ", has_skip_ ? "with" : "without", " a residual input, called ",
         skip ? "with one" : "without");
  if (skip && skip->shape() != y.shape())
    fail("oneDNN convolution: residual input ", skip->shape().str(), " != output ", y.shape().str());
  if (kind_ == Kind::flipped) {
    turn_kernels(weights, turned_.data(), turned_.size());
    weights = turned_.data();
  }
  memory user = memory_of(user_weights_, weights);
  to_weights_.execute(dnnl_stream(), user, weights_);
  if (reorder_data_weights_) to_data_weights_.execute(dnnl_stream(), user, data_weights_);
  const bool conv = kind_ != Kind::deconv;
  x_ = memory_of(conv ? large_ : small_, x.data());
  const memory out = memory_of(conv ? small_ : large_, y.data());
  if (conv) {
    std::unordered_map<int, memory> args{{DNNL_ARG_SRC, x_},
                                         {DNNL_ARG_WEIGHTS, weights_},
                                         {DNNL_ARG_BIAS, memory_of(bias_, bias)},
                                         {DNNL_ARG_DST, out},
                                         {DNNL_ARG_SCRATCHPAD, thread_scratchpad(forward_scratch_)}};
    if (skip) args.insert({DNNL_ARG_ATTR_MULTIPLE_POST_OP(slope_ ? 1 : 0) | DNNL_ARG_SRC_1,
                           memory_of(small_, skip->data())});
    forward_.execute(dnnl_stream(), args);
    dnnl_stream().wait();
  } else {
    forward_.execute(dnnl_stream(), {{DNNL_ARG_DIFF_DST, x_},
                                     {DNNL_ARG_WEIGHTS, weights_},
                                     {DNNL_ARG_DIFF_SRC, out},
                                     {DNNL_ARG_SCRATCHPAD, thread_scratchpad(forward_scratch_)}});
    dnnl_stream().wait();
    add_bias_in_place(y, bias, slope_, skip);
  }
}

template <class A>
void DnnlConv<A>::backward(const Nhwc<A>& dz, Nhwc<A>* dx, float* weight_grad, float* bias_grad) {
  const bool conv = kind_ != Kind::deconv;
  const memory grad = memory_of(conv ? small_ : large_, dz.data());
  if (dx) {
    const memory out = memory_of(conv ? large_ : small_, dx->data());
    const memory scratch = thread_scratchpad(backward_data_scratch_);
    if (conv)
      backward_data_.execute(dnnl_stream(), {{DNNL_ARG_DIFF_DST, grad},
                                             {DNNL_ARG_WEIGHTS, data_weights_},
                                             {DNNL_ARG_DIFF_SRC, out},
                                             {DNNL_ARG_SCRATCHPAD, scratch}});
    else
      backward_data_.execute(dnnl_stream(), {{DNNL_ARG_SRC, grad},
                                             {DNNL_ARG_WEIGHTS, data_weights_},
                                             {DNNL_ARG_DST, out},
                                             {DNNL_ARG_SCRATCHPAD, scratch}});
  }
  // Backward weights takes the large side as its source and the small side as its output
  // gradient: for a convolution x and dL/dz, for a transposed one dL/dz and x.
  const memory scratch = thread_scratchpad(backward_weights_scratch_);
  if (conv)
    backward_weights_.execute(dnnl_stream(), {{DNNL_ARG_SRC, x_},
                                              {DNNL_ARG_DIFF_DST, grad},
                                              {DNNL_ARG_DIFF_WEIGHTS, diff_weights_},
                                              {DNNL_ARG_DIFF_BIAS, diff_bias_},
                                              {DNNL_ARG_SCRATCHPAD, scratch}});
  else
    backward_weights_.execute(dnnl_stream(), {{DNNL_ARG_SRC, grad},
                                              {DNNL_ARG_DIFF_DST, x_},
                                              {DNNL_ARG_DIFF_WEIGHTS, diff_weights_},
                                              {DNNL_ARG_SCRATCHPAD, scratch}});
  // A flipped layer's gradient comes out for the turned kernels: turned back as it is added.
  memory user = memory_of(user_weights_, kind_ == Kind::flipped ? turned_grad_.data() : weight_grad);
  add_weight_grad_.execute(dnnl_stream(), diff_weights_, user);
  dnnl_stream().wait();
  if (kind_ == Kind::flipped)
    for (std::size_t k = 0; k < turned_grad_.size(); k += 9)
      for (int t = 0; t < 9; ++t) weight_grad[k + t] += turned_grad_[k + 8 - t];
  if (conv) {
    const float* db = static_cast<const float*>(diff_bias_.get_data_handle());
    for (long c = 0; c < bias_.dims()[0]; ++c) bias_grad[c] += db[c];
  } else {
    add_channel_sums(dz, bias_grad);
  }
}

template class DnnlConv<bfloat16>;
template class DnnlConv<float>;

}  // namespace hernav::nn
