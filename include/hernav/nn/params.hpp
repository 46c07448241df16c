// All parameters of one network in one flat buffer, and their gradients in another of the same
// layout. Layers register their tensors while the network is built and keep only offsets, so
// Adam, clipping, Polyak averaging, checkpoints (and later an allreduce) each see one array.
#pragma once
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/nn/tensor.hpp"

namespace hernav::nn {

// One named tensor inside the flat buffer.
struct ParamInfo {
  std::string name;  // "enc.0.c1.weight"
  Shape shape;
  std::size_t offset = 0;
  std::size_t size = 0;
};

// A slice of a Params buffer; stays valid while the buffer grows during construction.
struct ParamView {
  std::size_t offset = 0;
  std::size_t size = 0;
};

template <class T>
class Params {
 public:
  Params() = default;
  Params(const Params&) = delete;  // layers point at this object
  Params& operator=(const Params&) = delete;

  // Adds a zero tensor named `name` and returns where it lives.
  ParamView add(const std::string& name, const Shape& shape);

  T* value(ParamView v) { return values_.data() + v.offset; }
  const T* value(ParamView v) const { return values_.data() + v.offset; }
  T* grad(ParamView v) { return grads_.data() + v.offset; }

  std::span<T> values() { return values_; }
  std::span<const T> values() const { return values_; }
  std::span<T> grads() { return grads_; }
  std::span<const T> grads() const { return grads_; }
  std::size_t size() const { return values_.size(); }
  const std::vector<ParamInfo>& tensors() const { return tensors_; }

  void zero_grad();
  // Copies every value from a network of the same layout (a target network from its online one).
  void copy_values_from(const Params& other);

 private:
  std::vector<T, Eigen::aligned_allocator<T>> values_;
  std::vector<T, Eigen::aligned_allocator<T>> grads_;
  std::vector<ParamInfo> tensors_;
};

// He-normal truncated at two standard deviations: std = sqrt(2 / fan_in), redrawn outside +-2 std.
template <class T>
void init_he_normal(std::span<T> values, int fan_in, Rng& rng);
// Same truncated normal with a given standard deviation.
template <class T>
void init_truncated_normal(std::span<T> values, double stddev, Rng& rng);

}  // namespace hernav::nn
