#include "hernav/nn/residual_block.hpp"

#include <algorithm>

#include "dnnl_eltwise.hpp"

namespace hernav::nn {

template <class T, template <class> class Layer>
ResidualBlock<T, Layer>::ResidualBlock(Params<T>& params, const std::string& name, int in_channels,
                                       int out_channels, int stride)
    : c1_(params, name + ".c1", in_channels, out_channels, stride),
      c2_(params, name + ".c2", out_channels, out_channels, 1),
      c3_(params, name + ".c3", out_channels, out_channels, 1) {}

template <class T, template <class> class Layer>
void ResidualBlock<T, Layer>::init(Rng& rng) {
  c1_.init(rng);
  c2_.init(rng);
  c3_.init(rng);
}

template <class T, template <class> class Layer>
Shape ResidualBlock<T, Layer>::output_shape(const Shape& input) const {
  return c1_.output_shape(input);
}

template <class T, template <class> class Layer>
double ResidualBlock<T, Layer>::forward_flops(const Shape& input) const {
  const Shape mid = c1_.output_shape(input);
  return c1_.forward_flops(input) + c2_.forward_flops(mid) + c3_.forward_flops(mid);
}

template <class T, template <class> class Layer>
Tensor<T>& ResidualBlock<T, Layer>::forward(const Tensor<T>& x) {
  Tensor<T>& a = c1_.forward(x);
  act_.forward(a);
  Tensor<T>& b = c2_.forward(a);
  act_.forward(b);
  Tensor<T>& y = c3_.forward(b);
  T* out = y.data();
  const T* skip = a.data();
  const long n = static_cast<long>(y.size());
#pragma omp parallel for simd schedule(static) if (n > 1 << 16)
  for (long i = 0; i < n; ++i) out[i] += skip[i];
  return y;
}

template <class T, template <class> class Layer>
Tensor<T>& ResidualBlock<T, Layer>::backward(const Tensor<T>& dy) {
  Tensor<T>& d_b = c3_.backward(dy);
  act_.backward(c2_.forward_output(), d_b);
  // dL/da = through c2 + through the skip, then through the LeakyReLU, in one pass, written over
  // c2's input gradient (dead once read) to keep one feature map less per block.
  Tensor<T>& d_a = c2_.backward(d_b);
  const T* a = c1_.forward_output().data();
  const T* skip = dy.data();
  T* d = d_a.data();
  const T slope = act_.slope;
  const long n = static_cast<long>(dy.size());
#pragma omp parallel for simd schedule(static) if (n > 1 << 16)
  for (long i = 0; i < n; ++i) d[i] = (a[i] > T(0) ? T(1) : slope) * (d[i] + skip[i]);
  return c1_.backward(d_a);
}

template <class T, template <class> class Layer>
template <class A>
Nhwc<A>& ResidualBlock<T, Layer>::dnnl_forward(const Nhwc<A>& x) {
  const float slope = static_cast<float>(act_.slope);
  Nhwc<A>& a = c1_.forward(x, {slope});
  Nhwc<A>& b = c2_.forward(a, {slope});
  return c3_.forward(b, {std::nullopt, &a});
}

template <class T, template <class> class Layer>
template <class A>
Nhwc<A>& ResidualBlock<T, Layer>::dnnl_backward(const Nhwc<A>& dy, GradientBuffers<A>& buffers) {
  const float slope = static_cast<float>(act_.slope);
  Nhwc<A>& d_b = buffers.spare(&dy);
  c3_.backward(dy, d_b);
  leaky_relu_backward(c2_.template dnnl_output<A>(), d_b, slope);
  // dL/da through c2 and through the skip, then through c1's LeakyReLU.
  Nhwc<A>& d_a = buffers.spare(&dy, &d_b);
  c2_.backward(d_b, d_a);
  leaky_relu_backward(c1_.template dnnl_output<A>(), d_a, slope, &dy);
  Nhwc<A>& dx = buffers.spare(&d_a);  // dy and d_b are spent
  c1_.backward(d_a, dx);
  return dx;
}

template <class T, template <class> class Layer>
Nhwc<bfloat16>& ResidualBlock<T, Layer>::forward(const Nhwc<bfloat16>& x) {
  return dnnl_forward(x);
}

template <class T, template <class> class Layer>
Nhwc<float>& ResidualBlock<T, Layer>::forward(const Nhwc<float>& x) {
  return dnnl_forward(x);
}

template <class T, template <class> class Layer>
Nhwc<bfloat16>& ResidualBlock<T, Layer>::backward(const Nhwc<bfloat16>& dy, GradientBuffers<bfloat16>& buffers) {
  return dnnl_backward(dy, buffers);
}

template <class T, template <class> class Layer>
Nhwc<float>& ResidualBlock<T, Layer>::backward(const Nhwc<float>& dy, GradientBuffers<float>& buffers) {
  return dnnl_backward(dy, buffers);
}

template class ResidualBlock<float, Conv2d>;
template class ResidualBlock<double, Conv2d>;
template class ResidualBlock<float, ConvTranspose2d>;
template class ResidualBlock<double, ConvTranspose2d>;

}  // namespace hernav::nn
