// How fast can oneDNN run the autoencoder's convolutions on this CPU at all? Times, with the
// same oneDNN hernav links (fp32, NHWC activations, OMP_NUM_THREADS threads), each 3x3 layer of
// table A.3's autoencoder (or the default preset's) at 64x64 (or RES), batch 32 (or BATCH):
// forward, backward data and backward weights, alone, median of 5 after a warm-up; then one
// large sgemm (2048^3) as the CPU's practical peak. The sum over layers is a floor under any
// training step built on these kernels (it leaves out the dense layers, the element-wise passes,
// the loss and Adam). It builds against oneDNN 2.x (Debian's) and 3.x, whose API differs
// (onednn3_ceiling.sh runs both; data_parallel_ceiling.sh runs half batches side by side).
//   g++ -O2 -std=c++17 experiments/nn-speed/dnnl_ceiling.cpp -o /tmp/dnnl_ceiling -ldnnl
//   OMP_NUM_THREADS=2 /tmp/dnnl_ceiling [thesis|default] [RES] [BATCH]
#include <oneapi/dnnl/dnnl.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <oneapi/dnnl/dnnl.hpp>
#include <string>
#include <vector>

using namespace dnnl;
using tag = memory::format_tag;
using dt = memory::data_type;

namespace {

struct Layer {
  int large_channels, small_channels, stride, large_side;  // the convolution large -> small
};

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

template <class F>
double median_of_five(F run) {
  run();
  std::vector<double> t;
  for (int i = 0; i < 5; ++i) {
    const double t0 = seconds_now();
    run();
    t.push_back(seconds_now() - t0);
  }
  std::sort(t.begin(), t.end());
  return t[2];
}

// A residual block's three convolutions; a decoder block's first is a transposed convolution,
// which runs as the convolution it is the adjoint of (large = its output).
std::vector<Layer> layers(bool thesis, int resolution) {
  const std::vector<int> enc = thesis ? std::vector<int>{3, 4, 8, 16, 32, 64, 128} : std::vector<int>{3, 8, 16, 32, 64, 64, 64};
  const std::vector<int> dec = thesis ? std::vector<int>{16, 256, 128, 64, 32, 16, 3} : std::vector<int>{16, 64, 64, 32, 16, 8, 3};
  const std::vector<int> strides = thesis ? std::vector<int>{2, 2, 2, 2, 2, 1} : std::vector<int>{2, 2, 2, 2, 1, 1};
  std::vector<Layer> out;
  int side = resolution;
  for (int i = 0; i < 6; ++i) {
    out.push_back({enc[i], enc[i + 1], strides[i], side});
    side /= strides[i];
    out.push_back({enc[i + 1], enc[i + 1], 1, side});
    out.push_back({enc[i + 1], enc[i + 1], 1, side});
  }
  for (int i = 0; i < 6; ++i) {
    side *= strides[i];
    out.push_back({dec[i + 1], dec[i], strides[i], side});
    out.push_back({dec[i + 1], dec[i + 1], 1, side});
    out.push_back({dec[i + 1], dec[i + 1], 1, side});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const bool thesis = argc < 2 || std::string(argv[1]) != "default";
  const int resolution = argc < 3 ? 64 : std::atoi(argv[2]);
  if (resolution < 64 || resolution % 64 != 0) {
    std::fprintf(stderr, "dnnl_ceiling: the resolution must be a multiple of 64, got %s\n", argv[2]);
    return 1;
  }
  const int batch = argc < 4 ? 32 : std::atoi(argv[3]);
  if (batch < 1) {
    std::fprintf(stderr, "dnnl_ceiling: the batch must be a positive count, got %s\n", argv[3]);
    return 1;
  }
  const dnnl_version_t* v = dnnl_version();
  std::printf("# oneDNN %d.%d.%d\n", v->major, v->minor, v->patch);
  engine eng(engine::kind::cpu, 0);
  stream s(eng);
  double total = 0, flops = 0;
  for (const Layer& l : layers(thesis, resolution)) {
    const int small_side = (l.large_side - 1) / l.stride + 1;
    const memory::desc large({batch, l.large_channels, l.large_side, l.large_side}, dt::f32, tag::nhwc);
    const memory::desc small({batch, l.small_channels, small_side, small_side}, dt::f32, tag::nhwc);
    const memory::desc weights({l.small_channels, l.large_channels, 3, 3}, dt::f32, tag::any);
    const memory::desc bias({l.small_channels}, dt::f32, tag::x);
    const memory::dims strides{l.stride, l.stride}, pad{1, 1};
#if DNNL_VERSION_MAJOR >= 3
    const convolution_forward::primitive_desc f(eng, prop_kind::forward_training, algorithm::convolution_direct, large,
                                                weights, bias, small, strides, pad, pad);
    const convolution_backward_data::primitive_desc d(eng, algorithm::convolution_direct, large, weights, small,
                                                      strides, pad, pad, f);
    const convolution_backward_weights::primitive_desc w(eng, algorithm::convolution_direct, large, weights, bias,
                                                         small, strides, pad, pad, f);
#else
    const convolution_forward::primitive_desc f(
        convolution_forward::desc(prop_kind::forward_training, algorithm::convolution_direct, large, weights, bias,
                                  small, strides, pad, pad),
        eng);
    const convolution_backward_data::primitive_desc d(
        convolution_backward_data::desc(algorithm::convolution_direct, large, weights, small, strides, pad, pad), eng, f);
    const convolution_backward_weights::primitive_desc w(
        convolution_backward_weights::desc(algorithm::convolution_direct, large, weights, bias, small, strides, pad, pad),
        eng, f);
#endif
    memory x(large, eng), y(small, eng), dx(large, eng), dy(small, eng), b(bias, eng), db(bias, eng);
    memory fw(f.weights_desc(), eng), dw_data(d.weights_desc(), eng), dw(w.diff_weights_desc(), eng);
    for (memory* m : {&x, &y, &dx, &dy, &b, &db, &fw, &dw_data, &dw}) {
      float* p = static_cast<float*>(m->get_data_handle());
      for (std::size_t i = 0; i < m->get_desc().get_size() / sizeof(float); ++i) p[i] = 0.01f * float(i % 13) - 0.05f;
    }
    convolution_forward forward(f);
    convolution_backward_data backward_data(d);
    convolution_backward_weights backward_weights(w);
    const double t = median_of_five([&] {
      forward.execute(s, {{DNNL_ARG_SRC, x}, {DNNL_ARG_WEIGHTS, fw}, {DNNL_ARG_BIAS, b}, {DNNL_ARG_DST, y}});
      backward_data.execute(s, {{DNNL_ARG_DIFF_DST, dy}, {DNNL_ARG_WEIGHTS, dw_data}, {DNNL_ARG_DIFF_SRC, dx}});
      backward_weights.execute(s, {{DNNL_ARG_SRC, x}, {DNNL_ARG_DIFF_DST, dy}, {DNNL_ARG_DIFF_WEIGHTS, dw},
                                   {DNNL_ARG_DIFF_BIAS, db}});
      s.wait();
    });
    const double layer_flops = 3.0 * 2 * batch * double(l.small_channels) * l.large_channels * 9 * small_side * small_side;
    total += t;
    flops += layer_flops;
    std::printf("%4d -> %4d stride %d at %3d: %.4f s, %6.1f GFLOP/s  [%s | %s | %s]\n", l.large_channels,
                l.small_channels, l.stride, l.large_side, t, layer_flops / t / 1e9, f.impl_info_str(),
                d.impl_info_str(), w.impl_info_str());
  }
  std::printf("%s autoencoder's 3x3 layers at %dx%d, batch %d, three passes: %.4f s, %.1f GFLOP, %.1f GFLOP/s\n",
              thesis ? "table A.3's" : "the default preset's", resolution, resolution, batch, total, flops / 1e9,
              flops / total / 1e9);
  const int n = 2048;
  std::vector<float> a(std::size_t(n) * n, 0.5f), bm(std::size_t(n) * n, 0.25f), c(std::size_t(n) * n);
  const double g = median_of_five([&] { dnnl_sgemm('N', 'N', n, n, n, 1.f, a.data(), n, bm.data(), n, 0.f, c.data(), n); });
  std::printf("sgemm %d^3: %.1f GFLOP/s\n", n, 2.0 * n * n * n / g / 1e9);
}
