#include "hernav/nn/lstm.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "hernav/nn/gemm.hpp"
#include "hernav/nn/gemm_bf16.hpp"

namespace hernav::nn {
namespace {

template <class T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <class T>
using Arr = Eigen::Map<Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic>, 0, Eigen::OuterStride<>>;

// Rows [r, r + n) of a column-major (rows x cols) block as an array with the right stride.
template <class T>
Arr<T> rows_of(T* data, Eigen::Index all_rows, Eigen::Index r, Eigen::Index n, Eigen::Index cols) {
  return Arr<T>(data + r, n, cols, Eigen::OuterStride<>(all_rows));
}

}  // namespace

template <class T>
Lstm<T>::Lstm(Params<T>& params, const std::string& name, int input_size, int hidden_size)
    : params_(params), in_(input_size), hidden_(hidden_size) {
  w_ih_ = params.add(name + ".weight_ih", {4 * hidden_, in_});
  w_hh_ = params.add(name + ".weight_hh", {4 * hidden_, hidden_});
  bias_ = params.add(name + ".bias", {4 * hidden_});
}

template <class T>
void Lstm<T>::init(Rng& rng) {
  init_truncated_normal(std::span<T>(params_.value(w_ih_), w_ih_.size), std::sqrt(1.0 / in_), rng);
  init_truncated_normal(std::span<T>(params_.value(w_hh_), w_hh_.size), std::sqrt(1.0 / hidden_), rng);
  T* b = params_.value(bias_);
  std::fill_n(b, bias_.size, T(0));
  std::fill_n(b + hidden_, hidden_, T(1));
}

template <class T>
void Lstm<T>::set_precision(Precision precision) {
  bf16_ = checked_bf16<T>("lstm", precision);
}

template <class T>
double Lstm<T>::forward_flops(int steps, int batch) const {
  return 2.0 * steps * batch * 4.0 * hidden_ * (in_ + hidden_);
}

template <class T>
Tensor<T>& Lstm<T>::forward(const Tensor<T>& x, const Tensor<T>* h0, const Tensor<T>* c0) {
  const Shape& s = x.shape();
  if (s.rank() != 3 || s[2] != in_) fail("lstm: expected input [T, B, ", in_, "], got ", s.str());
  const int steps = s[0], batch = s[1], H = hidden_, G = 4 * hidden_;
  const Shape state{batch, H};
  for (const Tensor<T>* t : {h0, c0})
    if (t && t->shape() != state) fail("lstm: initial state must be ", state.str(), ", got ", t->shape().str());
  input_ = &x;
  forward_bf16_ = bf16_ && steps > 0;  // no product to round for an empty sequence
  h0_.resize(state), c0_.resize(state);
  if (h0) std::copy_n(h0->data(), h0->size(), h0_.data()); else h0_.zero();
  if (c0) std::copy_n(c0->data(), c0->size(), c0_.data()); else c0_.zero();
  gates_.resize({steps, batch, G});
  c_.resize({steps, batch, H});
  h_.resize({steps, batch, H});
  tanh_c_.resize({steps, batch, H});
  const T* w_ih = params_.value(w_ih_);
  const T* w_hh = params_.value(w_hh_);
  const Eigen::Map<const Vec<T>> b(params_.value(bias_), G);
  const long cols = static_cast<long>(steps) * batch;
  // The input projection of all steps at once; each step then adds W_hh h_{t-1}.
  const auto recurrence = [&](const T* h_prev, long offset, T* g) {
    if constexpr (std::is_same_v<T, float>) {
      if (forward_bf16_) {
        bfloat16* h16 = h16_.data() + offset * H;
        round_to_bf16(h_prev, h16, static_cast<std::size_t>(batch) * H);
        step_product_->run(h16, g);
        return;
      }
    }
    gemm<T>(false, false, G, batch, H, T(1), w_hh, G, h_prev, H, T(1), g, G);
  };
  if constexpr (std::is_same_v<T, float>) {
    if (forward_bf16_) {
      Bf16Product& projection = product_for(projection_, false, G, cols, in_, 0.0f);
      projection.pack(w_ih);
      projection.run(x16_.of(x.data(), x.size()), gates_.data());
      step_product_ = &product_for(recurrence_, false, G, batch, H, 1.0f);
      step_product_->pack(w_hh);
      h16_.resize(static_cast<std::size_t>(cols) * H);
    }
  }
  if (!forward_bf16_) gemm<T>(false, false, G, cols, in_, T(1), w_ih, G, x.data(), in_, T(0), gates_.data(), G);
  gates_.matrix(G, cols).colwise() += b;
  for (int t = 0; t < steps; ++t) {
    const std::size_t off = static_cast<std::size_t>(t) * batch;
    const T* h_prev = t ? h_.data() + (off - batch) * H : h0_.data();
    const T* c_prev = t ? c_.data() + (off - batch) * H : c0_.data();
    T* g = gates_.data() + off * G;
    recurrence(h_prev, static_cast<long>(off), g);
    auto i = rows_of(g, G, 0, H, batch), f = rows_of(g, G, H, H, batch);
    auto u = rows_of(g, G, 2 * H, H, batch), o = rows_of(g, G, 3 * H, H, batch);
    i = T(1) / (T(1) + (-i).exp());
    f = T(1) / (T(1) + (-f).exp());
    u = u.tanh();
    o = T(1) / (T(1) + (-o).exp());
    Eigen::Map<Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic>> c(c_.data() + off * H, H, batch);
    Eigen::Map<Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic>> h(h_.data() + off * H, H, batch);
    c = f * Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic>>(c_prev, H, batch) + i * u;
    Eigen::Map<Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic>> tc(tanh_c_.data() + off * H, H, batch);
    tc = c.tanh();
    h = o * tc;
  }
  h_last_.resize(state), c_last_.resize(state);
  if (steps > 0) {
    const std::size_t last = static_cast<std::size_t>(steps - 1) * batch * H;
    std::copy_n(h_.data() + last, h_last_.size(), h_last_.data());
    std::copy_n(c_.data() + last, c_last_.size(), c_last_.data());
  } else {
    h_last_ = h0_, c_last_ = c0_;
  }
  return h_;
}

template <class T>
Tensor<T>& Lstm<T>::backward(const Tensor<T>& dh, int steps) {
  const Tensor<T>& x = *input_;
  if (dh.shape() != h_.shape()) fail("lstm: gradient shape ", dh.shape().str(), " != output ", h_.shape().str());
  const int all = x.dim(0), batch = x.dim(1), H = hidden_, G = 4 * hidden_;
  if (steps < 0 || steps > all) steps = all;
  const long cols = static_cast<long>(steps) * batch;
  const T* w_ih = params_.value(w_ih_);
  const T* w_hh = params_.value(w_hh_);
  d_gates_.resize({steps, batch, G});
  dh_next_.resize({batch, H}), dc_.resize({batch, H}), d_h_.resize({batch, H});
  dh_next_.zero(), dc_.zero();
  Bf16Product* recurrence_back = nullptr;
  if constexpr (std::is_same_v<T, float>) {
    if (forward_bf16_) {
      dg16_.resize(static_cast<std::size_t>(cols) * G);
      recurrence_back = &product_for(recurrence_back_, true, H, batch, G, 0.0f);
      recurrence_back->pack(w_hh);
    }
  }
  using A = Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic>;
  for (int t = steps - 1; t >= 0; --t) {
    const std::size_t off = static_cast<std::size_t>(t) * batch;
    T* g = gates_.data() + off * G;
    T* dg = d_gates_.data() + off * G;
    auto i = rows_of(g, G, 0, H, batch), f = rows_of(g, G, H, H, batch);
    auto u = rows_of(g, G, 2 * H, H, batch), o = rows_of(g, G, 3 * H, H, batch);
    const Eigen::Map<const A> tc(tanh_c_.data() + off * H, H, batch);
    const Eigen::Map<const A> c_prev(t ? c_.data() + (off - batch) * H : c0_.data(), H, batch);
    const Eigen::Map<const A> dh_t(dh.data() + off * H, H, batch);
    Eigen::Map<A> dh_next(dh_next_.data(), H, batch), dc(dc_.data(), H, batch);
    Eigen::Map<A> d_h(d_h_.data(), H, batch);
    d_h = dh_t + dh_next;
    dc += d_h * o * (T(1) - tc.square());
    rows_of(dg, G, 0, H, batch) = dc * u * i * (T(1) - i);
    rows_of(dg, G, H, H, batch) = dc * c_prev * f * (T(1) - f);
    rows_of(dg, G, 2 * H, H, batch) = dc * i * (T(1) - u.square());
    rows_of(dg, G, 3 * H, H, batch) = d_h * tc * o * (T(1) - o);
    dc *= f;
    if constexpr (std::is_same_v<T, float>) {
      if (forward_bf16_) {
        bfloat16* dg16 = dg16_.data() + off * G;
        round_to_bf16(dg, dg16, static_cast<std::size_t>(batch) * G);
        recurrence_back->run(dg16, dh_next_.data());
        continue;
      }
    }
    gemm<T>(true, false, H, batch, G, T(1), w_hh, G, dg, G, T(0), dh_next_.data(), H);
  }
  dh0_ = dh_next_;
  dc0_ = dc_;
  if (steps == 0) {
    dx_.resize({0, batch, in_});
    return dx_;
  }
  const T* dg = d_gates_.data();
  T* g_hh = params_.grad(w_hh_);
  Eigen::Map<Vec<T>> g_b(params_.grad(bias_), G);
  g_b += d_gates_.matrix(G, cols).rowwise().sum();
  if constexpr (std::is_same_v<T, float>) {
    if (forward_bf16_) {
      // h16_ holds each step's input state, h0 first: one product for W_hh's whole gradient.
      const bfloat16* dg16 = dg16_.data();
      gemm_bf16(false, true, G, in_, cols, dg16, G, x16_.data(), in_, 1.0f, params_.grad(w_ih_), G);
      gemm_bf16(false, true, G, H, cols, dg16, G, h16_.data(), H, 1.0f, g_hh, G);
      dx_.resize(need_input_grad ? Shape{steps, batch, in_} : Shape{});
      if (need_input_grad) {
        Bf16Product& back = product_for(projection_back_, true, in_, cols, G, 0.0f);
        back.pack(w_ih);
        back.run(dg16, dx_.data());
      }
      return dx_;
    }
  }
  gemm<T>(false, true, G, in_, cols, T(1), dg, G, x.data(), in_, T(1), params_.grad(w_ih_), G);
  gemm<T>(false, true, G, H, batch, T(1), dg, G, h0_.data(), H, T(1), g_hh, G);
  gemm<T>(false, true, G, H, cols - batch, T(1), dg + static_cast<long>(batch) * G, G, h_.data(), H, T(1), g_hh, G);
  if (need_input_grad) {
    dx_.resize({steps, batch, in_});
    gemm<T>(true, false, in_, cols, G, T(1), w_ih, G, dg, G, T(0), dx_.data(), in_);
  } else {
    dx_.resize({});
  }
  return dx_;
}

template class Lstm<float>;
template class Lstm<double>;

}  // namespace hernav::nn
