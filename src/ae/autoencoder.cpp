#include "hernav/ae/autoencoder.hpp"

#include <algorithm>

#include "hernav/nn/loss.hpp"

namespace hernav::ae {

template <class T>
Autoencoder<T>::Autoencoder(const ModelConfig& config, std::uint64_t seed)
    : config_((config.validate(), config)),
      fc1_(params_, "fc1", config.ints(config.encoder_widths).back() * config.side() * config.side(), config.latent),
      fc2_(params_, "fc2", config.latent, config.bottleneck_channels * config.side() * config.side()),
      unflatten_({config.bottleneck_channels, config.side(), config.side()}) {
  // Registration order fixes the buffer layout: fc1, fc2 (above), encoder, decoder.
  const auto ew = config.ints(config.encoder_widths), es = config.ints(config.encoder_strides);
  const auto dw = config.ints(config.decoder_widths), ds = config.ints(config.decoder_strides);
  int channels = config.channels;
  for (std::size_t i = 0; i < ew.size(); ++i) {
    encoder_.push_back(std::make_unique<nn::EncoderBlock<T>>(params_, cat("enc.", i), channels, ew[i], es[i]));
    channels = ew[i];
  }
  channels = config.bottleneck_channels;
  for (std::size_t i = 0; i < dw.size(); ++i) {
    decoder_.push_back(std::make_unique<nn::DecoderBlock<T>>(params_, cat("dec.", i), channels, dw[i], ds[i]));
    channels = dw[i];
  }
  set_need_input_grad(false);
  Rng rng(seed);
  for (auto& b : encoder_) b->init(rng);
  fc1_.init(rng);
  fc2_.init(rng);
  for (auto& b : decoder_) b->init(rng);
}

template <class T>
void Autoencoder<T>::set_need_input_grad(bool need) {
  encoder_.front()->set_need_input_grad(need);
}

template <class T>
void Autoencoder<T>::set_precision(nn::Precision precision) {
  // In bf16 the blocks pass activations to each other in oneDNN's nhwc order; the images, the
  // dense layers and the loss see nchw.
  const auto set = [&](auto& blocks) {
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const bool inner = precision == nn::Precision::bf16;
      const nn::Layout in = inner && i > 0 ? nn::Layout::nhwc : nn::Layout::nchw;
      const nn::Layout out = inner && i + 1 < blocks.size() ? nn::Layout::nhwc : nn::Layout::nchw;
      blocks[i]->set_precision(precision, in, out);
    }
  };
  set(encoder_);
  set(decoder_);
  precision_ = precision;
}

template <class T>
nn::Tensor<T>& Autoencoder<T>::encode(const nn::Tensor<T>& x) {
  const nn::Shape expected{x.shape().rank() ? x.dim(0) : 0, config_.channels, config_.resolution, config_.resolution};
  if (x.shape() != expected) fail("autoencoder: expected images ", expected.str(), ", got ", x.shape().str());
  const nn::Tensor<T>* h = &x;
  for (auto& b : encoder_) h = &b->forward(*h);
  return fc1_.forward(*h);
}

template <class T>
nn::Tensor<T>& Autoencoder<T>::forward(const nn::Tensor<T>& x) {
  const nn::Tensor<T>& z = encode(x);
  z_act_.resize(z.shape());
  std::copy_n(z.data(), z.size(), z_act_.data());
  act_.forward(z_act_);
  nn::Tensor<T>& d = fc2_.forward(z_act_);
  act_.forward(d);
  const nn::Tensor<T>* h = &unflatten_.forward(d);
  for (auto& b : decoder_) h = &b->forward(*h);
  return const_cast<nn::Tensor<T>&>(*h);
}

template <class T>
void Autoencoder<T>::backward(const nn::Tensor<T>& d_reconstruction, const nn::Tensor<T>* d_latent) {
  const nn::Tensor<T>* g = &d_reconstruction;
  for (auto it = decoder_.rbegin(); it != decoder_.rend(); ++it) g = &(*it)->backward(*g);
  nn::Tensor<T>& d_fc2 = unflatten_.backward(*g);
  act_.backward(fc2_.forward_output(), d_fc2);
  nn::Tensor<T>& d_z = fc2_.backward(d_fc2);
  act_.backward(z_act_, d_z);
  if (d_latent) {
    if (d_latent->shape() != d_z.shape())
      fail("autoencoder: latent gradient ", d_latent->shape().str(), " != latent ", d_z.shape().str());
    d_z.array() += d_latent->array();
  }
  g = &fc1_.backward(d_z);
  for (auto it = encoder_.rbegin(); it != encoder_.rend(); ++it) g = &(*it)->backward(*g);
  input_grad_ = g;
}

template <class T>
double Autoencoder<T>::train_step(const nn::Tensor<T>& x, nn::Adam<T>& adam, double clip_value) {
  params_.zero_grad();
  const nn::Tensor<T>& y = forward(x);
  const double loss = nn::mse_loss(y, x, loss_grad_);
  backward(loss_grad_);
  if (clip_value > 0) nn::clip_by_value(params_.grads(), static_cast<T>(clip_value));
  adam.step(params_.values(), params_.grads());
  return loss;
}

template <class T>
double Autoencoder<T>::forward_flops(int batch) const {
  double flops = 0;
  nn::Shape s{batch, config_.channels, config_.resolution, config_.resolution};
  for (const auto& b : encoder_) {
    flops += b->forward_flops(s);
    s = b->output_shape(s);
  }
  flops += fc1_.forward_flops(static_cast<std::size_t>(batch)) + fc2_.forward_flops(static_cast<std::size_t>(batch));
  s = {batch, config_.bottleneck_channels, config_.side(), config_.side()};
  for (const auto& b : decoder_) {
    flops += b->forward_flops(s);
    s = b->output_shape(s);
  }
  return flops;
}

template class Autoencoder<float>;
template class Autoencoder<double>;

}  // namespace hernav::ae
