#include "hernav/ae/autoencoder.hpp"

#include <algorithm>
#include <type_traits>

#include "hernav/core/error.hpp"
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
  // Registered last, so a model without it keeps the layout of one made before it existed.
  if (config.linear_path)
    linear_ = std::make_unique<nn::TiedLinear<T>>(
        params_, "linear", config.channels * config.resolution * config.resolution, config.latent);
  set_need_input_grad(false);
  Rng rng(seed);
  for (auto& b : encoder_) b->init(rng);
  fc1_.init(rng);
  fc2_.init(rng);
  for (auto& b : decoder_) b->init(rng);
  // The linear path starts at zero, so training starts from table A.3's model (a random one
  // swamped the reconstruction: experiments/autoencoder-probes/).
}

template <class T>
void Autoencoder<T>::start_linear_path(const Eigen::MatrixXf& basis, const Eigen::VectorXf& mean) {
  const long inputs = static_cast<long>(config_.channels) * config_.resolution * config_.resolution;
  if (!linear_) fail("ae.train.linear_start: pca needs ae.model.linear_path: true");
  if (basis.rows() != inputs || basis.cols() != config_.latent || mean.size() != inputs)
    fail("autoencoder: a linear start of ", basis.rows(), " x ", basis.cols(), " for a model of ", inputs,
         " inputs and a code of ", config_.latent);
  const auto tensor = [&](const std::string& name) {
    for (const auto& t : params_.tensors())
      if (t.name == name) return std::span<T>(params_.values().data() + t.offset, t.size);
    fail("autoencoder: no parameter ", name);
  };
  // The tied weight is latent x inputs, column-major: basis^T.
  Eigen::Map<Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>>(tensor("linear.weight").data(), config_.latent, inputs) =
      basis.transpose().cast<T>();
  const Eigen::VectorXf code_bias = -(basis.transpose() * mean);
  std::copy_n(code_bias.data(), code_bias.size(), tensor("linear.code_bias").data());
  std::copy_n(mean.data(), mean.size(), tensor("linear.input_bias").data());
  for (const std::string& name : {std::string("fc1.weight"), cat("dec.", decoder_.size() - 1, ".c1.weight")}) {
    const std::span<T> w = tensor(name);
    std::fill(w.begin(), w.end(), T(0));
  }
}

template <class T>
void Autoencoder<T>::set_need_input_grad(bool need) {
  encoder_.front()->set_need_input_grad(need);
  if (linear_) linear_->need_input_grad = need;
  need_input_grad_ = need;
}

template <class T>
void Autoencoder<T>::set_precision(nn::Precision precision, nn::ConvLibrary library) {
  nn::checked_bf16<T>("autoencoder", precision);
  if (library == nn::ConvLibrary::automatic) fail("autoencoder: resolve the convolutions' library before setting it");
  if (library == nn::ConvLibrary::onednn && !std::is_same_v<T, float>) fail("autoencoder: oneDNN runs float models only");
  fc1_.set_precision(precision);
  fc2_.set_precision(precision);
  if (linear_) linear_->set_precision(precision);
  precision_ = precision;
  library_ = library;
}

namespace {

// The blocks on oneDNN in A (bfloat16 or float): the NCHW images or gradients converted to NHWC
// at the chain's start and back at its end (nn/nhwc.hpp).
template <class A>
const nn::Tensor<float>& blocks_on_dnnl(auto& blocks, nn::Nhwc<A>& in, nn::Tensor<float>& out,
                                        const nn::Tensor<float>& x) {
  nn::to_nhwc(x, in);
  const nn::Nhwc<A>* h = &in;
  for (auto& b : blocks) h = &b->forward(*h);
  nn::to_nchw(*h, out);
  return out;
}

template <class A>
const nn::Tensor<float>& blocks_backward_on_dnnl(auto& blocks, nn::GradientBuffers<A>& buffers,
                                                 nn::Tensor<float>& grad_out, const nn::Tensor<float>& dy) {
  nn::Nhwc<A>& first = buffers.spare(nullptr);
  nn::to_nhwc(dy, first);
  const nn::Nhwc<A>* g = &first;
  for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) g = &(*it)->backward(*g, buffers);
  if (g->size())
    nn::to_nchw(*g, grad_out);
  else
    grad_out.resize({});  // the first layer computes no input gradient
  return grad_out;
}

}  // namespace

// On oneDNN the blocks hand each other NHWC activations (nn/nhwc.hpp); the images, the dense
// layers and the loss see fp32 NCHW, converted at the ends of the encoder's and the decoder's
// blocks.
template <class T>
const nn::Tensor<T>& Autoencoder<T>::run_blocks(auto& blocks, DnnlEnds& io, const nn::Tensor<T>& x) {
  if constexpr (std::is_same_v<T, float>) {
    if (precision_ == nn::Precision::bf16) return blocks_on_dnnl(blocks, io.in16, io.out, x);
    if (library_ == nn::ConvLibrary::onednn) return blocks_on_dnnl(blocks, io.in32, io.out, x);
  }
  const nn::Tensor<T>* h = &x;
  for (auto& b : blocks) h = &b->forward(*h);
  return *h;
}

template <class T>
const nn::Tensor<T>& Autoencoder<T>::run_blocks_backward(auto& blocks, DnnlEnds& io, const nn::Tensor<T>& dy) {
  if constexpr (std::is_same_v<T, float>) {
    if (precision_ == nn::Precision::bf16) return blocks_backward_on_dnnl(blocks, gradients16_, io.grad_out, dy);
    if (library_ == nn::ConvLibrary::onednn) return blocks_backward_on_dnnl(blocks, gradients32_, io.grad_out, dy);
  }
  const nn::Tensor<T>* g = &dy;
  for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) g = &(*it)->backward(*g);
  return *g;
}

template <class T>
nn::Tensor<T>& Autoencoder<T>::encode(const nn::Tensor<T>& x) {
  const nn::Shape expected{x.shape().rank() ? x.dim(0) : 0, config_.channels, config_.resolution, config_.resolution};
  if (x.shape() != expected) fail("autoencoder: expected images ", expected.str(), ", got ", x.shape().str());
  const nn::Tensor<T>& conv = fc1_.forward(run_blocks(encoder_, encoder_io_, x));
  z_.resize(conv.shape());
  std::copy_n(conv.data(), conv.size(), z_.data());
  if (linear_) z_.array() += linear_->encode(x).array();
  return z_;
}

template <class T>
nn::Tensor<T>& Autoencoder<T>::forward(const nn::Tensor<T>& x) {
  const nn::Tensor<T>& z = encode(x);
  z_act_.resize(z.shape());
  std::copy_n(z.data(), z.size(), z_act_.data());
  act_.forward(z_act_);
  nn::Tensor<T>& d = fc2_.forward(z_act_);
  act_.forward(d);
  const nn::Tensor<T>& conv = run_blocks(decoder_, decoder_io_, unflatten_.forward(d));
  reconstruction_.resize(conv.shape());
  std::copy_n(conv.data(), conv.size(), reconstruction_.data());
  if (linear_) reconstruction_.array() += linear_->decode(z).array();
  return reconstruction_;
}

template <class T>
void Autoencoder<T>::backward(const nn::Tensor<T>& d_reconstruction, const nn::Tensor<T>* d_latent) {
  nn::Tensor<T>& d_fc2 = unflatten_.backward(run_blocks_backward(decoder_, decoder_io_, d_reconstruction));
  act_.backward(fc2_.forward_output(), d_fc2);
  nn::Tensor<T>& d_z = fc2_.backward(d_fc2);
  act_.backward(z_act_, d_z);
  if (linear_) d_z.array() += linear_->code_gradient(d_reconstruction).array();
  if (d_latent) {
    if (d_latent->shape() != d_z.shape())
      fail("autoencoder: latent gradient ", d_latent->shape().str(), " != latent ", d_z.shape().str());
    d_z.array() += d_latent->array();
  }
  input_grad_ = &run_blocks_backward(encoder_, encoder_io_, fc1_.backward(d_z));
  if (linear_) {
    const nn::Tensor<T>& linear = linear_->backward(d_z);
    if (need_input_grad_) {
      input_grad_sum_.resize(input_grad_->shape());
      input_grad_sum_.array() = input_grad_->array() + linear.array();
      input_grad_ = &input_grad_sum_;
    }
  }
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
  if (linear_) flops += linear_->forward_flops(static_cast<std::size_t>(batch));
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
