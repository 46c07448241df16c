#include "hernav/nn/dense.hpp"

#include <algorithm>
#include <type_traits>

#include "hernav/nn/gemm.hpp"
#include "hernav/nn/gemm_bf16.hpp"

namespace hernav::nn {
namespace {

template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;

}  // namespace

template <class T>
Dense<T>::Dense(Params<T>& params, const std::string& name, int in_features, int out_features)
    : params_(params), in_(in_features), out_(out_features) {
  weight_ = params.add(name + ".weight", {out_, in_});
  bias_ = params.add(name + ".bias", {out_});
}

template <class T>
void Dense<T>::init(Rng& rng) {
  init_he_normal(std::span<T>(params_.value(weight_), weight_.size), in_, rng);
  std::fill_n(params_.value(bias_), bias_.size, T(0));
}

template <class T>
void Dense<T>::set_precision(Precision precision) {
  bf16_ = checked_bf16<T>("dense", precision);
}

template <class T>
Tensor<T>& Dense<T>::forward(const Tensor<T>& x) {
  const Shape& s = x.shape();
  if (s.rank() < 1 || (s.rank() == 4 ? s[1] * s[2] * s[3] != in_ : s[s.rank() - 1] != in_))
    fail("dense: expected input [..., ", in_, "], got ", s.str());
  const auto rows = static_cast<Eigen::Index>(x.size() / static_cast<std::size_t>(in_));
  if (s.rank() == 1) y_.resize({out_});
  else if (s.rank() == 2 || s.rank() == 4) y_.resize({s[0], out_});
  else y_.resize({s[0], s[1], out_});
  input_ = &x;
  forward_bf16_ = bf16_;
  const Eigen::Map<const Vec<T>> b(params_.value(bias_), out_);
  if constexpr (std::is_same_v<T, float>) {
    if (bf16_) {
      gemm_bf16(false, false, out_, rows, in_, weight16_.of(params_.value(weight_), weight_.size), out_,
                x16_.of(x.data(), x.size()), in_, 0.0f, y_.data(), out_);
      y_.matrix(out_, rows).colwise() += b;
      return y_;
    }
  }
  gemm<T>(false, false, out_, rows, in_, T(1), params_.value(weight_), out_, x.data(), in_, T(0), y_.data(), out_);
  y_.matrix(out_, rows).colwise() += b;
  return y_;
}

template <class T>
Tensor<T>& Dense<T>::backward(const Tensor<T>& dy) {
  const Tensor<T>& x = *input_;
  if (dy.shape() != y_.shape()) fail("dense: gradient shape ", dy.shape().str(), " != output ", y_.shape().str());
  const auto rows = static_cast<Eigen::Index>(x.size() / static_cast<std::size_t>(in_));
  const auto d = dy.matrix(out_, rows);
  Eigen::Map<Vec<T>> gb(params_.grad(bias_), out_);
  gb += d.rowwise().sum();
  if constexpr (std::is_same_v<T, float>) {
    if (forward_bf16_) {
      const bfloat16* dy16 = dy16_.of(dy.data(), dy.size());
      gemm_bf16(false, true, out_, in_, rows, dy16, out_, x16_.data(), in_, 1.0f, params_.grad(weight_), out_);
      dx_.resize(need_input_grad ? x.shape() : Shape{});
      if (need_input_grad)
        gemm_bf16(true, false, in_, rows, out_, weight16_.data(), out_, dy16, out_, 0.0f, dx_.data(), in_);
      return dx_;
    }
  }
  gemm<T>(false, true, out_, in_, rows, T(1), dy.data(), out_, x.data(), in_, T(1), params_.grad(weight_), out_);
  if (need_input_grad) {
    dx_.resize(x.shape());
    gemm<T>(true, false, in_, rows, out_, T(1), params_.value(weight_), out_, dy.data(), out_, T(0), dx_.data(), in_);
  } else {
    dx_.resize({});
  }
  return dx_;
}

template class Dense<float>;
template class Dense<double>;

}  // namespace hernav::nn
