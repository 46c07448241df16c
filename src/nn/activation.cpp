#include "hernav/nn/activation.hpp"

namespace hernav::nn {
namespace {

template <class T>
void check(const char* what, const Tensor<T>& y, const Tensor<T>& dy) {
  if (y.shape() != dy.shape()) fail(what, ": gradient shape ", dy.shape().str(), " != output ", y.shape().str());
}

}  // namespace

template <class T>
void LeakyRelu<T>::forward(Tensor<T>& x) const {
  T* p = x.data();
  const long n = static_cast<long>(x.size());
  const T a = slope;
#pragma omp parallel for simd schedule(static) if (n > 1 << 16)
  for (long i = 0; i < n; ++i) p[i] = p[i] > T(0) ? p[i] : a * p[i];
}

template <class T>
void LeakyRelu<T>::backward(const Tensor<T>& y, Tensor<T>& dy) const {
  check("leaky_relu", y, dy);
  const T* v = y.data();
  T* d = dy.data();
  const long n = static_cast<long>(y.size());
  const T a = slope;
#pragma omp parallel for simd schedule(static) if (n > 1 << 16)
  for (long i = 0; i < n; ++i) d[i] = v[i] > T(0) ? d[i] : a * d[i];
}

template <class T>
void Relu<T>::forward(Tensor<T>& x) const {
  x.array() = x.array().max(T(0));
}

template <class T>
void Relu<T>::backward(const Tensor<T>& y, Tensor<T>& dy) const {
  check("relu", y, dy);
  dy.array() = (y.array() > T(0)).select(dy.array(), T(0));
}

template struct LeakyRelu<float>;
template struct LeakyRelu<double>;
template struct Relu<float>;
template struct Relu<double>;

}  // namespace hernav::nn
