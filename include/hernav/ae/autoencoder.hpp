// The convolutional autoencoder of thesis table A.3 (and torch_reference.py's AE):
//   encoder: residual blocks (Conv2d) -> flatten -> dense to the latent code z
//   decoder: LeakyReLU(z) -> dense -> LeakyReLU -> reshape (bottleneck, side, side)
//            -> residual blocks (ConvTranspose2d); no activation on the output
// With `linear_path`, a linear autoencoder with tied weights runs beside them (nn/tied_linear.hpp):
// z += W pixels + b, and the reconstruction += W^T z + b'.
// Sizes come from ModelConfig. One flat parameter buffer; T = float to train, double to check.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "hernav/ae/model_config.hpp"
#include "hernav/nn/activation.hpp"
#include "hernav/nn/nhwc.hpp"
#include "hernav/nn/dense.hpp"
#include "hernav/nn/optim.hpp"
#include "hernav/nn/precision.hpp"
#include "hernav/nn/reshape.hpp"
#include "hernav/nn/residual_block.hpp"
#include "hernav/nn/tied_linear.hpp"

namespace hernav::ae {

template <class T>
class Autoencoder {
 public:
  // Builds and initialises (He-normal, zero biases) from `seed`.
  explicit Autoencoder(const ModelConfig& config, std::uint64_t seed = 1);
  Autoencoder(const Autoencoder&) = delete;
  Autoencoder& operator=(const Autoencoder&) = delete;

  const ModelConfig& config() const { return config_; }
  nn::Params<T>& params() { return params_; }
  const nn::Params<T>& params() const { return params_; }

  // x: (N, channels, resolution, resolution). Returns the reconstruction (same shape); latent()
  // then holds z, (N, latent). Keeps pointers into x: keep it alive until backward.
  nn::Tensor<T>& forward(const nn::Tensor<T>& x);
  const nn::Tensor<T>& latent() const { return z_; }
  // Back-propagates dL/dreconstruction (and, optionally, dL/dz of a loss on the code), adding to
  // the parameter gradients.
  void backward(const nn::Tensor<T>& d_reconstruction, const nn::Tensor<T>* d_latent = nullptr);
  // dL/dx after backward, when set_need_input_grad(true) (off by default: training never needs it).
  const nn::Tensor<T>& input_grad() const { return *input_grad_; }
  void set_need_input_grad(bool need);
  // The layers' arithmetic and the library of the fp32 convolutions (nn/precision.hpp; both
  // resolved): fp32 on Eigen by default; bf16 through oneDNN, or fp32 convolutions on oneDNN,
  // for float models (activations between the blocks in NHWC order, nn/nhwc.hpp).
  void set_precision(nn::Precision precision, nn::ConvLibrary library = nn::ConvLibrary::eigen);
  nn::Precision precision() const { return precision_; }

  // Starts the linear path at a linear code (`basis`: inputs x latent, orthonormal columns;
  // `mean`: inputs), z = basis^T (x - mean) and the reconstruction mean + basis z, and the
  // convolutions' parts of both at zero (fc1's weights and the first layer of the last decoder
  // block, whose input and output are then zero), so that the model reconstructs as the code
  // does and the convolutions learn what it misses (ae.train.linear_start: pca).
  void start_linear_path(const Eigen::MatrixXf& basis, const Eigen::VectorXf& mean);

  // The encoder alone: (N, latent) codes.
  nn::Tensor<T>& encode(const nn::Tensor<T>& x);

  // Forward, MSE against the input, backward, gradients clipped to [-clip_value, clip_value] (none
  // when 0), one Adam step. Returns the loss before the step.
  double train_step(const nn::Tensor<T>& x, nn::Adam<T>& adam, double clip_value);

  double forward_flops(int batch) const;

 private:
  ModelConfig config_;
  nn::Params<T> params_;
  std::vector<std::unique_ptr<nn::EncoderBlock<T>>> encoder_;
  nn::Dense<T> fc1_, fc2_;
  std::unique_ptr<nn::TiedLinear<T>> linear_;  // the linear path, when configured
  nn::Reshape<T> unflatten_;
  std::vector<std::unique_ptr<nn::DecoderBlock<T>>> decoder_;
  nn::LeakyRelu<T> act_;
  // On oneDNN: a chain of blocks' NHWC input (bf16 or fp32), and the NCHW output and input
  // gradient at its ends; the gradients in between live in the GradientBuffers, shared by both
  // chains.
  struct DnnlEnds {
    nn::Nhwc<nn::bfloat16> in16;
    nn::Nhwc<float> in32;
    nn::Tensor<T> out, grad_out;
  };
  // The blocks, run on Eigen or (float models) on oneDNN between conversions at their ends.
  const nn::Tensor<T>& run_blocks(auto& blocks, DnnlEnds& io, const nn::Tensor<T>& x);
  const nn::Tensor<T>& run_blocks_backward(auto& blocks, DnnlEnds& io, const nn::Tensor<T>& dy);
  DnnlEnds encoder_io_, decoder_io_;
  nn::GradientBuffers<nn::bfloat16> gradients16_;
  nn::GradientBuffers<float> gradients32_;
  nn::Tensor<T> z_, z_act_, reconstruction_, loss_grad_, input_grad_sum_;
  const nn::Tensor<T>* input_grad_ = nullptr;
  bool need_input_grad_ = false;
  nn::Precision precision_ = nn::Precision::fp32;
  nn::ConvLibrary library_ = nn::ConvLibrary::eigen;
};

}  // namespace hernav::ae
