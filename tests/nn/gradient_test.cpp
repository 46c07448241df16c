// One table of gradient checks: every layer, the residual blocks, the LSTM over 6 steps (with its
// initial state, and with BPTT cut short), the losses and a whole small autoencoder. Each case runs
// in double precision; the loss is a random projection sum(out * R), and the analytic gradients of
// parameters and inputs must match central finite differences to a relative error of 1e-4.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "hernav/ae/autoencoder.hpp"
#include "hernav/nn/activation.hpp"
#include "hernav/nn/conv.hpp"
#include "hernav/nn/dense.hpp"
#include "hernav/nn/tied_linear.hpp"
#include "hernav/nn/loss.hpp"
#include "hernav/nn/lstm.hpp"
#include "hernav/nn/reshape.hpp"
#include "hernav/nn/residual_block.hpp"
#include "../support/scoped_tiles.hpp"

namespace hernav::nn {
namespace {

using D = double;

struct Probe {
  std::unique_ptr<Params<D>> params = std::make_unique<Params<D>>();
  std::shared_ptr<std::vector<Tensor<D>>> inputs = std::make_shared<std::vector<Tensor<D>>>();
  std::vector<std::string> input_names;
  std::shared_ptr<void> keep;  // the layers under test
  std::function<const Tensor<D>&()> forward;
  // Gradients of the inputs for dL/doutput = dy (parameter gradients go to params->grads()).
  std::function<std::vector<const Tensor<D>*>(const Tensor<D>& dy)> backward;
};

Tensor<D> random_tensor(const Shape& shape, Rng& rng, double scale = 1.0) {
  Tensor<D> t(shape);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = scale * rng.normal();
  return t;
}

void add_input(Probe& p, const std::string& name, Tensor<D> t) {
  p.inputs->push_back(std::move(t));
  p.input_names.push_back(name);
}

void randomise_params(Params<D>& params, Rng& rng, double scale = 0.5) {
  for (D& v : params.values()) v = scale * rng.normal();
}

// A layer whose forward(x) and backward(dy) return tensors (Conv2d, Dense, blocks, Reshape).
template <class Layer, class... Args>
Probe single_input(Shape input, Args&&... args) {
  Probe p;
  Rng rng(3);
  auto layer = std::make_shared<Layer>(std::forward<Args>(args)...);
  p.keep = layer;
  add_input(p, "x", random_tensor(input, rng));
  p.forward = [in = p.inputs, layer]() -> const Tensor<D>& { return layer->forward((*in)[0]); };
  p.backward = [layer](const Tensor<D>& dy) { return std::vector<const Tensor<D>*>{&layer->backward(dy)}; };
  return p;
}

template <template <class> class Layer>
std::function<Probe()> layer_case(Shape input, int in, int out, int stride) {
  return [=] {
    Probe p;
    Rng rng(3);
    auto layer = std::make_shared<Layer<D>>(*p.params, "layer", in, out, stride);
    p.keep = layer;
    randomise_params(*p.params, rng);
    add_input(p, "x", random_tensor(input, rng));
    p.forward = [in = p.inputs, layer]() -> const Tensor<D>& { return layer->forward((*in)[0]); };
    p.backward = [layer](const Tensor<D>& dy) { return std::vector<const Tensor<D>*>{&layer->backward(dy)}; };
    return p;
  };
}

template <class Act>
std::function<Probe()> activation_case() {
  return [] {
    Probe p;
    Rng rng(4);
    struct State {
      Act act;
      Tensor<D> y, dx;
    };
    auto s = std::make_shared<State>();
    p.keep = s;
    add_input(p, "x", random_tensor({2, 3, 4, 5}, rng));
    p.forward = [in = p.inputs, s]() -> const Tensor<D>& {
      s->y = (*in)[0];
      s->act.forward(s->y);
      return s->y;
    };
    p.backward = [s](const Tensor<D>& dy) {
      s->dx = dy;
      s->act.backward(s->y, s->dx);
      return std::vector<const Tensor<D>*>{&s->dx};
    };
    return p;
  };
}

std::function<Probe()> loss_case(LossKind kind) {
  return [kind] {
    Probe p;
    Rng rng(5);
    struct State {
      Tensor<D> loss, grad, dx;
    };
    auto s = std::make_shared<State>();
    p.keep = s;
    add_input(p, "prediction", random_tensor({12}, rng, 2.0));
    add_input(p, "target", random_tensor({12}, rng, 2.0));
    auto mask = std::make_shared<std::vector<D>>(12, 1.0);
    (*mask)[3] = 0.0, (*mask)[7] = 0.0;
    p.forward = [in = p.inputs, s, kind, mask]() -> const Tensor<D>& {
      s->loss.resize({1});
      s->grad.resize({12});
      const auto& pr = (*in)[0];
      const auto& t = (*in)[1];
      s->loss[0] = regression_loss<D>(kind, std::span<const D>(pr.data(), 12), std::span<const D>(t.data(), 12),
                                      *mask, std::span<D>(s->grad.data(), 12), 1.0);
      return s->loss;
    };
    p.backward = [s](const Tensor<D>& dy) {
      s->dx = s->grad;
      s->dx.array() *= dy[0];
      return std::vector<const Tensor<D>*>{&s->dx, nullptr};  // the target is not differentiated
    };
    return p;
  };
}

std::function<Probe()> lstm_case(int steps, int backprop_steps) {
  return [=] {
    Probe p;
    Rng rng(6);
    const int batch = 3, in = 5, hidden = 4;
    auto lstm = std::make_shared<Lstm<D>>(*p.params, "lstm", in, hidden);
    struct State {
      Tensor<D> out;
    };
    auto s = std::make_shared<State>();
    p.keep = std::make_shared<std::pair<std::shared_ptr<Lstm<D>>, std::shared_ptr<State>>>(lstm, s);
    randomise_params(*p.params, rng);
    add_input(p, "x", random_tensor({steps, batch, in}, rng));
    add_input(p, "h0", random_tensor({batch, hidden}, rng));
    add_input(p, "c0", random_tensor({batch, hidden}, rng));
    // The loss sees the first `backprop_steps` outputs only, as the online half of a double-Q batch.
    p.forward = [in = p.inputs, lstm, s, backprop_steps]() -> const Tensor<D>& {
      const Tensor<D>& h = lstm->forward((*in)[0], &(*in)[1], &(*in)[2]);
      s->out.resize({backprop_steps, h.dim(1), h.dim(2)});
      std::copy_n(h.data(), s->out.size(), s->out.data());
      return s->out;
    };
    p.backward = [lstm, s, steps, backprop_steps](const Tensor<D>& dy) {
      static thread_local Tensor<D> dh;
      dh.resize({steps, dy.dim(1), dy.dim(2)});
      dh.zero();
      std::copy_n(dy.data(), dy.size(), dh.data());
      const Tensor<D>& dx = lstm->backward(dh, backprop_steps);
      static thread_local Tensor<D> dx_full;
      dx_full.resize({steps, dy.dim(1), lstm->input_size()});
      dx_full.zero();
      std::copy_n(dx.data(), dx.size(), dx_full.data());
      return std::vector<const Tensor<D>*>{&dx_full, &lstm->grad_h0(), &lstm->grad_c0()};
    };
    return p;
  };
}

std::function<Probe()> autoencoder_case(bool linear_path = false) {
  return [linear_path] {
    Probe p;
    ae::ModelConfig config;
    config.linear_path = linear_path;
    config.resolution = 32;
    config.latent = 8;
    config.bottleneck_channels = 4;
    config.encoder_widths = {2, 2, 3, 3, 4, 4};
    config.decoder_widths = {4, 3, 3, 2, 2, 3};
    config.encoder_strides = {2, 2, 2, 2, 1, 1};  // a 2 x 2 bottleneck: a 1 x 1 one leaves most taps in the padding
    config.decoder_strides = {2, 2, 2, 2, 1, 1};
    auto net = std::make_shared<ae::Autoencoder<D>>(config, 9);
    net->set_need_input_grad(true);
    // Non-zero biases: with zero ones this tiny decoder's pre-activations crowd within 1e-3 of the
    // LeakyReLU kink, where finite differences (not the gradients) go wrong.
    Rng bias_rng(1);
    for (const auto& t : net->params().tensors())
      if (t.name.ends_with("bias"))
        for (std::size_t i = 0; i < t.size; ++i) net->params().values()[t.offset + i] = 0.1 * bias_rng.normal();
    p.keep = net;
    p.params.reset();  // the model owns its buffer; point at it below
    Rng rng(7);
    add_input(p, "x", random_tensor({2, 3, 32, 32}, rng));
    p.forward = [in = p.inputs, net]() -> const Tensor<D>& { return net->forward((*in)[0]); };
    p.backward = [net](const Tensor<D>& dy) {
      net->backward(dy);
      return std::vector<const Tensor<D>*>{&net->input_grad()};
    };
    return p;
  };
}

struct GradientCase {
  const char* name;
  std::function<Probe()> make;
  // 0: the default; small values force the convolutions' multi-tile paths, which conv.cpp takes
  // only for images of at least 256 output pixels (smaller ones go whole, grouped).
  long tile_bytes = 0;
  int samples = 24;            // coordinates checked per tensor
};

// ||a - b|| / max(||a||, ||b||) over the sampled coordinates.
double relative_error(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0, na = 0, nb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff += (a[i] - b[i]) * (a[i] - b[i]);
    na += a[i] * a[i], nb += b[i] * b[i];
  }
  const double scale = std::max({std::sqrt(na), std::sqrt(nb), 1e-12});
  return std::sqrt(diff) / scale;
}

class GradientCheck : public ::testing::TestWithParam<GradientCase> {};

TEST_P(GradientCheck, MatchesCentralDifferences) {
  const GradientCase& c = GetParam();
  const test::ScopedConvTileBytes tiles(c.tile_bytes);
  Probe p = c.make();
  Params<D>* params = p.params.get();
  if (!params) params = &std::static_pointer_cast<ae::Autoencoder<D>>(p.keep)->params();

  Rng rng(11);
  const Tensor<D> out0 = p.forward();
  const Tensor<D> projection = random_tensor(out0.shape(), rng);
  auto loss = [&] {
    const Tensor<D>& out = p.forward();
    double sum = 0;
    for (std::size_t i = 0; i < out.size(); ++i) sum += out[i] * projection[i];
    return sum;
  };
  params->zero_grad();
  p.forward();
  std::vector<Tensor<D>> input_grads;
  for (const Tensor<D>* g : p.backward(projection)) input_grads.push_back(g ? *g : Tensor<D>());
  const std::vector<D> param_grads(params->grads().begin(), params->grads().end());

  const double h = 1e-6;
  const int samples = c.samples;  // coordinates checked per tensor
  auto check = [&](const std::string& what, D* values, const D* analytic, std::size_t n) {
    std::vector<double> a, num;
    for (int s = 0; s < samples && s < static_cast<int>(n); ++s) {
      const std::size_t i = n <= static_cast<std::size_t>(samples) ? static_cast<std::size_t>(s) : rng.below(n);
      const D saved = values[i];
      values[i] = saved + h;
      const double up = loss();
      values[i] = saved - h;
      const double down = loss();
      values[i] = saved;
      a.push_back(analytic[i]);
      num.push_back((up - down) / (2 * h));
    }
    const double err = relative_error(a, num);
    EXPECT_LE(err, 1e-4) << c.name << ": " << what;
    double norm = 0;
    for (const double x : num) norm += x * x;
    EXPECT_GT(norm, 0.0) << c.name << ": " << what << " has no gradient at all";
  };
  for (const auto& t : params->tensors())
    check(t.name, params->values().data() + t.offset, param_grads.data() + t.offset, t.size);
  for (std::size_t k = 0; k < p.inputs->size(); ++k) {
    Tensor<D>& x = (*p.inputs)[k];
    if (input_grads[k].size()) check(p.input_names[k], x.data(), input_grads[k].data(), x.size());
  }
}

Probe dense_probe(Shape input) {
  Probe p;
  Rng rng(8);
  auto layer = std::make_shared<Dense<D>>(*p.params, "dense", 7, 5);
  p.keep = layer;
  randomise_params(*p.params, rng);
  add_input(p, "x", random_tensor(input, rng));
  p.forward = [in = p.inputs, layer]() -> const Tensor<D>& { return layer->forward((*in)[0]); };
  p.backward = [layer](const Tensor<D>& dy) { return std::vector<const Tensor<D>*>{&layer->backward(dy)}; };
  return p;
}

// The linear autoencoder as the autoencoder runs it: reconstruction = W^T (W x + b) + b', with the
// code's gradient from the decode passed back into the encode.
Probe tied_linear_probe() {
  Probe p;
  Rng rng(12);
  auto layer = std::make_shared<TiedLinear<D>>(*p.params, "tied", 7, 3);
  layer->need_input_grad = true;
  p.keep = layer;
  randomise_params(*p.params, rng);
  add_input(p, "x", random_tensor({4, 7}, rng));
  p.forward = [in = p.inputs, layer]() -> const Tensor<D>& { return layer->decode(layer->encode((*in)[0])); };
  p.backward = [layer](const Tensor<D>& dy) {
    return std::vector<const Tensor<D>*>{&layer->backward(layer->code_gradient(dy))};
  };
  return p;
}

INSTANTIATE_TEST_SUITE_P(
    Layers, GradientCheck,
    ::testing::Values(
        GradientCase{"conv2d_stride1", layer_case<Conv2d>({2, 3, 5, 6}, 3, 4, 1)},
        GradientCase{"conv2d_stride2_odd", layer_case<Conv2d>({2, 3, 7, 6}, 3, 4, 2)},
        // 17x16 outputs (272 pixels) in tiles of 2 rows, the last of 1: 5000 / (18 taps x 16 x 8 bytes)
        GradientCase{"conv2d_stride2_tiled", layer_case<Conv2d>({2, 2, 34, 32}, 2, 3, 2), 5000},
        GradientCase{"conv2d_grouped_images", layer_case<Conv2d>({7, 3, 4, 4}, 3, 2, 1)},
        GradientCase{"conv_transpose2d_grouped_images", layer_case<ConvTranspose2d>({7, 2, 3, 3}, 2, 3, 2)},
        GradientCase{"conv_transpose2d_stride1", layer_case<ConvTranspose2d>({2, 3, 5, 4}, 3, 2, 1)},
        GradientCase{"conv_transpose2d_stride2", layer_case<ConvTranspose2d>({2, 3, 4, 3}, 3, 2, 2)},
        // 17x16 inputs (the small side) in tiles of 2 rows, the last of 1: 7000 / (27 taps x 16 x 8)
        GradientCase{"conv_transpose2d_stride2_tiled", layer_case<ConvTranspose2d>({2, 2, 17, 16}, 2, 3, 2), 7000},
        GradientCase{"dense", [] { return dense_probe({3, 7}); }},
        GradientCase{"dense_sequence", [] { return dense_probe({2, 3, 7}); }},
        GradientCase{"tied_linear", tied_linear_probe},
        GradientCase{"leaky_relu", activation_case<LeakyRelu<D>>()},
        GradientCase{"relu", activation_case<Relu<D>>()},
        GradientCase{"reshape", [] { return single_input<Reshape<D>>({2, 12}, Shape{3, 2, 2}); }},
        GradientCase{"encoder_block", layer_case<EncoderBlock>({2, 3, 8, 8}, 3, 4, 2)},
        GradientCase{"decoder_block", layer_case<DecoderBlock>({2, 4, 4, 4}, 4, 3, 2)},
        GradientCase{"encoder_block_stride1", layer_case<EncoderBlock>({2, 3, 4, 4}, 3, 3, 1)},
        GradientCase{"lstm_6_steps", lstm_case(6, 6)},
        GradientCase{"lstm_bptt_4_of_6", lstm_case(6, 4)},
        GradientCase{"mse_loss_masked", loss_case(LossKind::mse)},
        GradientCase{"huber_loss_masked", loss_case(LossKind::huber)},
        GradientCase{"autoencoder_32px", autoencoder_case(), 0, 8},
        GradientCase{"autoencoder_32px_linear_path", autoencoder_case(true), 0, 8}),
    [](const ::testing::TestParamInfo<GradientCase>& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace hernav::nn
