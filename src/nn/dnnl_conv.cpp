#include "dnnl_conv.hpp"

#include "hernav/core/error.hpp"

namespace hernav::nn {

using dnnl::memory;
using tag = memory::format_tag;
using dt = memory::data_type;

dnnl::engine& dnnl_engine() {
  static dnnl::engine engine(dnnl::engine::kind::cpu, 0);
  return engine;
}

dnnl::stream& dnnl_stream() {
  static dnnl::stream stream(dnnl_engine());
  return stream;
}

DnnlConv::Move DnnlConv::into(const memory::desc& user, const memory::desc& inner) {
  Move m;
  m.user = memory(user, dnnl_engine(), DNNL_MEMORY_NONE);
  if (user == inner) {
    m.inner = m.user;
    return m;
  }
  m.inner = memory(inner, dnnl_engine());
  m.reorder = dnnl::reorder(m.user, m.inner);
  m.needed = true;
  return m;
}

DnnlConv::Move DnnlConv::out_of(const memory::desc& inner, const memory::desc& user, bool accumulate) {
  Move m;
  m.user = memory(user, dnnl_engine(), DNNL_MEMORY_NONE);
  if (user == inner && !accumulate) {
    m.inner = m.user;
    return m;
  }
  m.inner = memory(inner, dnnl_engine());
  dnnl::primitive_attr attr;
  if (accumulate) {
    dnnl::post_ops sum;
    sum.append_sum(1.0f);
    attr.set_post_ops(sum);
  }
  m.reorder = dnnl::reorder(dnnl::reorder::primitive_desc(m.inner, m.user, attr));
  m.needed = true;
  return m;
}

void DnnlConv::run_in(Move& m, const float* data) {
  m.user.set_data_handle(const_cast<float*>(data));
  if (m.needed) m.reorder.execute(dnnl_stream(), m.user, m.inner);
}

void DnnlConv::run_out(Move& m, float* data) {
  m.user.set_data_handle(data);
  if (m.needed) m.reorder.execute(dnnl_stream(), m.inner, m.user);
}

DnnlConv::DnnlConv(Kind kind, int batch, int in_channels, int out_channels, int in_height, int in_width, int stride,
                   Precision precision, Layout in, Layout out)
    : kind_(kind), batch_(batch), in_height_(in_height), in_width_(in_width), out_layout_(out) {
  if (precision != Precision::bf16) fail("DnnlConv: runs bf16 only (fp32 runs on Eigen)");
  const dt compute = dt::bf16;
  // A transposed convolution runs as the convolution it is the adjoint of (oneDNN's own
  // deconvolutions were 2-4x slower on our shapes): that convolution maps our output (the large
  // side) to our input, and torch's (in, out, 3, 3) weights are its (out, in, 3, 3) ones.
  const bool deconv = kind == Kind::deconv;
  const int large_channels = deconv ? out_channels : in_channels, small_channels = deconv ? in_channels : out_channels;
  const int large_height = deconv ? in_height * stride : in_height, large_width = deconv ? in_width * stride : in_width;
  const int small_height = (large_height - 1) / stride + 1, small_width = (large_width - 1) / stride + 1;
  const memory::dims large_dims{batch, large_channels, large_height, large_width};
  const memory::dims small_dims{batch, small_channels, small_height, small_width};
  const memory::dims weight_dims{small_channels, large_channels, 3, 3};
  const memory::dims strides{stride, stride}, pad{1, 1};
  const auto order = [](Layout l) { return l == Layout::nhwc ? tag::nhwc : tag::nchw; };
  const memory::desc user_large(large_dims, dt::f32, order(deconv ? out : in));
  const memory::desc user_small(small_dims, dt::f32, order(deconv ? in : out));
  const memory::desc user_weights(weight_dims, dt::f32, tag::oihw);
  const memory::desc any_large(large_dims, compute, tag::any), any_small(small_dims, compute, tag::any);
  const memory::desc any_large_f32(large_dims, dt::f32, tag::any), any_small_f32(small_dims, dt::f32, tag::any);
  const memory::desc any_weights(weight_dims, compute, tag::any), any_diff_weights(weight_dims, dt::f32, tag::any);
  const memory::desc bias_desc({small_channels}, dt::f32, tag::x);
  dnnl::engine& engine = dnnl_engine();
  using namespace dnnl;
  // The convolution large -> small: forward, backward data (small -> large) and backward weights.
  // Its forward gives a convolution's output and a transposed one's input gradient, its backward
  // data a convolution's input gradient and a transposed one's output. Only a convolution's
  // forward adds the bias (a transposed one's is added by add_bias).
  const convolution_forward::primitive_desc f =
      deconv ? convolution_forward::primitive_desc(
                   convolution_forward::desc(prop_kind::forward_training, algorithm::convolution_direct, any_large,
                                             any_weights, any_small_f32, strides, pad, pad),
                   engine)
             : convolution_forward::primitive_desc(
                   convolution_forward::desc(prop_kind::forward_training, algorithm::convolution_direct, any_large,
                                             any_weights, bias_desc, any_small_f32, strides, pad, pad),
                   engine);
  const convolution_backward_data::primitive_desc d(
      convolution_backward_data::desc(algorithm::convolution_direct, any_large_f32, any_weights, any_small, strides,
                                      pad, pad),
      engine, f);
  const convolution_backward_weights::primitive_desc w =
      deconv ? convolution_backward_weights::primitive_desc(
                   convolution_backward_weights::desc(algorithm::convolution_direct, any_large, any_diff_weights,
                                                      any_small, strides, pad, pad),
                   engine, f)
             : convolution_backward_weights::primitive_desc(
                   convolution_backward_weights::desc(algorithm::convolution_direct, any_large, any_diff_weights,
                                                      bias_desc, any_small, strides, pad, pad),
                   engine, f);
  // Which primitive plays which part of this layer, and the layouts of its operands.
  memory::desc src, weights, dst, diff_dst, data_weights, diff_src;
  if (!deconv) {
    forward_ = convolution_forward(f);
    backward_data_ = convolution_backward_data(d);
    src = f.src_desc(), weights = f.weights_desc(), dst = f.dst_desc();
    diff_dst = d.diff_dst_desc(), data_weights = d.weights_desc(), diff_src = d.diff_src_desc();
  } else {
    forward_ = convolution_backward_data(d);
    backward_data_ = convolution_forward(f);
    src = d.diff_dst_desc(), weights = d.weights_desc(), dst = d.diff_src_desc();
    diff_dst = f.src_desc(), data_weights = f.weights_desc(), diff_src = f.dst_desc();
  }
  backward_weights_ = convolution_backward_weights(w);
  const memory::desc& user_src = deconv ? user_small : user_large;
  const memory::desc& user_dst = deconv ? user_large : user_small;
  src_ = into(user_src, src);
  weights_ = into(user_weights, weights);
  dst_ = out_of(dst, user_dst);
  diff_dst_ = into(user_dst, diff_dst);
  data_weights_ = into(user_weights, data_weights);
  diff_src_ = out_of(diff_src, user_src);
  // Backward weights takes the large side as its source and the small side as its output
  // gradient: for a convolution x and dL/dy, for a transposed one dL/dy and x. It reuses the
  // operands forward and backward data reordered when the layouts agree (they usually do).
  const memory::desc& x_for_weights = deconv ? w.diff_dst_desc() : w.src_desc();
  const memory::desc& dy_for_weights = deconv ? w.src_desc() : w.diff_dst_desc();
  x_reused_ = x_for_weights == src;
  dy_reused_ = dy_for_weights == diff_dst;
  if (!x_reused_) x_for_weights_ = into(user_src, x_for_weights);
  if (!dy_reused_) dy_for_weights_ = into(user_dst, dy_for_weights);
  diff_weights_ = out_of(w.diff_weights_desc(), user_weights, /*accumulate=*/true);
  bias_ = memory(bias_desc, engine, DNNL_MEMORY_NONE);
  diff_bias_ = memory(bias_desc, engine);
  out_channels_ = out_channels;
  out_plane_ = static_cast<long>(deconv ? large_height * large_width : small_height * small_width);
}

void DnnlConv::forward(const float* x, const float* weights, const float* bias, float* y) {
  run_in(src_, x);
  run_in(weights_, weights);
  dst_.user.set_data_handle(y);
  if (kind_ == Kind::conv) {
    bias_.set_data_handle(const_cast<float*>(bias));
    forward_.execute(dnnl_stream(), {{DNNL_ARG_SRC, src_.inner},
                                     {DNNL_ARG_WEIGHTS, weights_.inner},
                                     {DNNL_ARG_BIAS, bias_},
                                     {DNNL_ARG_DST, dst_.inner}});
  } else {
    forward_.execute(dnnl_stream(), {{DNNL_ARG_DIFF_DST, src_.inner},
                                     {DNNL_ARG_WEIGHTS, weights_.inner},
                                     {DNNL_ARG_DIFF_SRC, dst_.inner}});
  }
  run_out(dst_, y);
  if (!x_reused_) run_in(x_for_weights_, x);
  dnnl_stream().wait();
  if (kind_ == Kind::deconv) add_bias(bias, y);
}

void DnnlConv::add_bias(const float* bias, float* y) const {
  const long planes = static_cast<long>(batch_) * out_channels_;
  if (out_layout_ == Layout::nchw) {
#pragma omp parallel for schedule(static) if (planes * out_plane_ > 1 << 16)
    for (long p = 0; p < planes; ++p) {
      const float b = bias[p % out_channels_];
      float* row = y + p * out_plane_;
      for (long i = 0; i < out_plane_; ++i) row[i] += b;
    }
  } else {
    const long pixels = static_cast<long>(batch_) * out_plane_;
#pragma omp parallel for schedule(static) if (planes * out_plane_ > 1 << 16)
    for (long p = 0; p < pixels; ++p) {
      float* pixel = y + p * out_channels_;
      for (int c = 0; c < out_channels_; ++c) pixel[c] += bias[c];
    }
  }
}

void DnnlConv::add_bias_grad(const float* dy, float* bias_grad) const {
  // Summed per channel in a fixed order, so the result does not depend on the thread count.
  std::vector<double> sums(static_cast<std::size_t>(out_channels_), 0.0);
  const bool nchw = out_layout_ == Layout::nchw;
  const long pixels = static_cast<long>(batch_) * out_plane_;
#pragma omp parallel for schedule(static) if (pixels * out_channels_ > 1 << 16)
  for (int c = 0; c < out_channels_; ++c) {
    double sum = 0;
    if (nchw) {
      for (int n = 0; n < batch_; ++n) {
        const float* plane = dy + (static_cast<long>(n) * out_channels_ + c) * out_plane_;
        for (long i = 0; i < out_plane_; ++i) sum += plane[i];
      }
    } else {
      for (long p = 0; p < pixels; ++p) sum += dy[p * out_channels_ + c];
    }
    sums[static_cast<std::size_t>(c)] = sum;
  }
  for (int c = 0; c < out_channels_; ++c) bias_grad[c] += static_cast<float>(sums[static_cast<std::size_t>(c)]);
}

void DnnlConv::backward(const float* dy, const float* weights, float* dx, float* weight_grad, float* bias_grad) {
  run_in(diff_dst_, dy);
  if (dx) {
    run_in(data_weights_, weights);
    diff_src_.user.set_data_handle(dx);
    if (kind_ == Kind::conv)
      backward_data_.execute(dnnl_stream(), {{DNNL_ARG_DIFF_DST, diff_dst_.inner},
                                             {DNNL_ARG_WEIGHTS, data_weights_.inner},
                                             {DNNL_ARG_DIFF_SRC, diff_src_.inner}});
    else
      backward_data_.execute(dnnl_stream(), {{DNNL_ARG_SRC, diff_dst_.inner},
                                             {DNNL_ARG_WEIGHTS, data_weights_.inner},
                                             {DNNL_ARG_DST, diff_src_.inner}});
    run_out(diff_src_, dx);
  }
  if (!dy_reused_) run_in(dy_for_weights_, dy);
  const memory& x = x_reused_ ? src_.inner : x_for_weights_.inner;
  const memory& grad = dy_reused_ ? diff_dst_.inner : dy_for_weights_.inner;
  const memory& large = kind_ == Kind::conv ? x : grad;
  const memory& small = kind_ == Kind::conv ? grad : x;
  if (kind_ == Kind::conv)
    backward_weights_.execute(dnnl_stream(), {{DNNL_ARG_SRC, large},
                                              {DNNL_ARG_DIFF_DST, small},
                                              {DNNL_ARG_DIFF_WEIGHTS, diff_weights_.inner},
                                              {DNNL_ARG_DIFF_BIAS, diff_bias_}});
  else
    backward_weights_.execute(dnnl_stream(), {{DNNL_ARG_SRC, large},
                                              {DNNL_ARG_DIFF_DST, small},
                                              {DNNL_ARG_DIFF_WEIGHTS, diff_weights_.inner}});
  run_out(diff_weights_, weight_grad);
  dnnl_stream().wait();
  if (kind_ == Kind::deconv) {
    add_bias_grad(dy, bias_grad);
  } else {
    const float* db = static_cast<const float*>(diff_bias_.get_data_handle());
    for (int c = 0; c < out_channels_; ++c) bias_grad[c] += db[c];
  }
}

}  // namespace hernav::nn
