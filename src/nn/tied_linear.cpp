#include "hernav/nn/tied_linear.hpp"

#include <algorithm>
#include <type_traits>

#include "hernav/nn/gemm.hpp"
#include "hernav/nn/gemm_bf16.hpp"

namespace hernav::nn {
namespace {

// The biases as vectors (the products go through nn::gemm, not Eigen's own).
template <class T>
using Bias = Eigen::Map<Eigen::Matrix<T, Eigen::Dynamic, 1>>;
template <class T>
using ConstBias = Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 1>>;

long rows_of(const Shape& s, int features, const char* what) {
  const std::size_t size = s.rank() ? s.size() : 0;
  if (s.rank() < 2 || size % static_cast<std::size_t>(features) != 0 || size / features != static_cast<std::size_t>(s[0]))
    fail("tied linear: expected ", what, " [N, ", features, "], got ", s.str());
  return s[0];
}

}  // namespace

template <class T>
TiedLinear<T>::TiedLinear(Params<T>& params, const std::string& name, int in_features, int out_features)
    : params_(params), in_(in_features), out_(out_features) {
  weight_ = params.add(name + ".weight", {out_, in_});
  code_bias_ = params.add(name + ".code_bias", {out_});
  input_bias_ = params.add(name + ".input_bias", {in_});
}

template <class T>
void TiedLinear<T>::set_precision(Precision precision) {
  bf16_ = checked_bf16<T>("tied linear", precision);
}

template <class T>
Tensor<T>& TiedLinear<T>::encode(const Tensor<T>& x) {
  const long n = rows_of(x.shape(), in_, "input");
  x_ = &x;
  forward_bf16_ = bf16_;
  code_.resize({static_cast<int>(n), out_});
  if constexpr (std::is_same_v<T, float>) {
    if (bf16_) {
      gemm_bf16(false, false, out_, n, in_, weight16_.of(params_.value(weight_), weight_.size), out_,
                x16_.of(x.data(), x.size()), in_, 0.0f, code_.data(), out_);
    }
  }
  if (!forward_bf16_)
    gemm<T>(false, false, out_, n, in_, T(1), params_.value(weight_), out_, x.data(), in_, T(0), code_.data(), out_);
  code_.matrix(out_, n).colwise() += ConstBias<T>(params_.value(code_bias_), out_);
  return code_;
}

template <class T>
Tensor<T>& TiedLinear<T>::decode(const Tensor<T>& z) {
  if (!x_) fail("tied linear: decode before encode");
  const long n = rows_of(z.shape(), out_, "code");
  z_ = &z;
  reconstruction_.resize({static_cast<int>(n), in_});
  if constexpr (std::is_same_v<T, float>) {
    if (forward_bf16_)  // the weight rounded in encode
      gemm_bf16(true, false, in_, n, out_, weight16_.data(), out_, z16_.of(z.data(), z.size()), out_, 0.0f,
                reconstruction_.data(), in_);
  }
  if (!forward_bf16_)
    gemm<T>(true, false, in_, n, out_, T(1), params_.value(weight_), out_, z.data(), out_, T(0),
            reconstruction_.data(), in_);
  reconstruction_.matrix(in_, n).colwise() += ConstBias<T>(params_.value(input_bias_), in_);
  return reconstruction_;
}

template <class T>
Tensor<T>& TiedLinear<T>::code_gradient(const Tensor<T>& d_reconstruction) {
  if (!z_) fail("tied linear: backward before decode");
  const long n = rows_of(d_reconstruction.shape(), in_, "reconstruction gradient");
  d_reconstruction_ = &d_reconstruction;
  d_code_.resize({static_cast<int>(n), out_});
  if constexpr (std::is_same_v<T, float>) {
    if (forward_bf16_)
      gemm_bf16(false, false, out_, n, in_, weight16_.data(), out_,
                dy16_.of(d_reconstruction.data(), d_reconstruction.size()), in_, 0.0f, d_code_.data(), out_);
  }
  if (!forward_bf16_)
    gemm<T>(false, false, out_, n, in_, T(1), params_.value(weight_), out_, d_reconstruction.data(), in_, T(0),
            d_code_.data(), out_);
  return d_code_;
}

template <class T>
Tensor<T>& TiedLinear<T>::backward(const Tensor<T>& dz) {
  if (!d_reconstruction_) fail("tied linear: backward before code_gradient");
  const long n = rows_of(dz.shape(), out_, "code gradient");
  const Tensor<T>& x = *x_;
  const Tensor<T>& z = *z_;
  const Tensor<T>& dy = *d_reconstruction_;
  Bias<T>(params_.grad(code_bias_), out_) += dz.matrix(out_, n).rowwise().sum();
  Bias<T>(params_.grad(input_bias_), in_) += dy.matrix(in_, n).rowwise().sum();
  const std::size_t code_size = static_cast<std::size_t>(n) * out_, input_size = static_cast<std::size_t>(n) * in_;
  if constexpr (std::is_same_v<T, float>) {
    if (forward_bf16_) {
      // The operands stacked in bf16: z and dy were rounded for the forward products already.
      codes16_.resize(2 * code_size), inputs16_.resize(2 * input_size);
      std::copy_n(z16_.data(), code_size, codes16_.data());
      round_to_bf16(dz.data(), codes16_.data() + code_size, code_size);
      std::copy_n(dy16_.data(), input_size, inputs16_.data());
      std::copy_n(x16_.data(), input_size, inputs16_.data() + input_size);
      gemm_bf16(false, true, out_, in_, 2 * n, codes16_.data(), out_, inputs16_.data(), in_, 1.0f,
                params_.grad(weight_), out_);
      dx_.resize(need_input_grad ? x.shape() : Shape{});
      if (need_input_grad)
        gemm_bf16(true, false, in_, n, out_, weight16_.data(), out_, codes16_.data() + code_size, out_, 0.0f,
                  dx_.data(), in_);
      return dx_;
    }
  }
  codes_.resize(2 * code_size), inputs_.resize(2 * input_size);
  std::copy_n(z.data(), code_size, codes_.data());
  std::copy_n(dz.data(), code_size, codes_.data() + code_size);
  std::copy_n(dy.data(), input_size, inputs_.data());
  std::copy_n(x.data(), input_size, inputs_.data() + input_size);
  gemm<T>(false, true, out_, in_, 2 * n, T(1), codes_.data(), out_, inputs_.data(), in_, T(1), params_.grad(weight_),
          out_);
  dx_.resize(need_input_grad ? x.shape() : Shape{});
  if (need_input_grad)
    gemm<T>(true, false, in_, n, out_, T(1), params_.value(weight_), out_, dz.data(), out_, T(0), dx_.data(), in_);
  return dx_;
}

template class TiedLinear<float>;
template class TiedLinear<double>;

}  // namespace hernav::nn
