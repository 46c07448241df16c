// Dense float (or double) arrays in row-major order: images as NCHW, sequences as (T, B, F).
// A Tensor owns its storage and keeps it when resized to the same or a smaller size, so a layer
// that resizes its buffers every call allocates only on the first call (or when shapes grow).
#pragma once
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include "hernav/core/error.hpp"

namespace hernav::nn {

// Up to four dimensions, outermost first; stored inline so building one never allocates.
class Shape {
 public:
  static constexpr int max_rank = 4;
  Shape() = default;
  Shape(std::initializer_list<int> dims);

  int rank() const { return rank_; }
  int operator[](int i) const { return dims_[static_cast<std::size_t>(i)]; }
  std::size_t size() const;
  bool operator==(const Shape& other) const;
  bool operator!=(const Shape& other) const { return !(*this == other); }
  std::string str() const;  // "[32, 3, 64, 64]"

 private:
  std::array<int, max_rank> dims_{};
  int rank_ = 0;
};

template <class T>
class Tensor {
 public:
  using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using MatrixMap = Eigen::Map<Matrix, Eigen::AlignedMax>;
  using ConstMatrixMap = Eigen::Map<const Matrix, Eigen::AlignedMax>;

  Tensor() = default;
  explicit Tensor(const Shape& shape) { resize(shape); }

  // New contents are unspecified (the old ones where the storage is kept).
  void resize(const Shape& shape) {
    shape_ = shape;
    if (shape.size() > storage_.size()) storage_.resize(shape.size());
  }
  // Same element count, new dimensions.
  void reshape(const Shape& shape) {
    if (shape.size() != shape_.size()) fail("tensor: cannot reshape ", shape_.str(), " to ", shape.str());
    shape_ = shape;
  }
  void fill(T value) { std::fill(storage_.begin(), storage_.begin() + static_cast<std::ptrdiff_t>(size()), value); }
  void zero() { fill(T(0)); }

  const Shape& shape() const { return shape_; }
  int dim(int i) const { return shape_[i]; }
  std::size_t size() const { return shape_.size(); }
  T* data() { return storage_.data(); }
  const T* data() const { return storage_.data(); }
  T& operator[](std::size_t i) { return storage_[i]; }
  const T& operator[](std::size_t i) const { return storage_[i]; }

  // The elements as a column-major rows x cols matrix (rows * cols == size()). For a tensor whose
  // last dimension is F, matrix(F, size() / F) has one sample per column.
  MatrixMap matrix(Eigen::Index rows, Eigen::Index cols) { return MatrixMap(data(), rows, cols); }
  ConstMatrixMap matrix(Eigen::Index rows, Eigen::Index cols) const { return ConstMatrixMap(data(), rows, cols); }
  Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>> array() {
    return Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>>(data(), static_cast<Eigen::Index>(size()));
  }
  Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>> array() const {
    return Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>>(data(), static_cast<Eigen::Index>(size()));
  }

 private:
  Shape shape_;
  std::vector<T, Eigen::aligned_allocator<T>> storage_;
};

}  // namespace hernav::nn
