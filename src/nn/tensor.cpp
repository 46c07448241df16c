#include "hernav/nn/tensor.hpp"

#include <algorithm>

namespace hernav::nn {

Shape::Shape(std::initializer_list<int> dims) {
  if (dims.size() > static_cast<std::size_t>(max_rank)) fail("tensor: at most ", max_rank, " dimensions");
  for (const int d : dims) {
    if (d < 0) fail("tensor: negative dimension ", d);
    dims_[static_cast<std::size_t>(rank_++)] = d;
  }
}

std::size_t Shape::size() const {
  std::size_t n = 1;
  for (int i = 0; i < rank_; ++i) n *= static_cast<std::size_t>(dims_[static_cast<std::size_t>(i)]);
  return rank_ == 0 ? 0 : n;
}

bool Shape::operator==(const Shape& other) const {
  return rank_ == other.rank_ && std::equal(dims_.begin(), dims_.begin() + rank_, other.dims_.begin());
}

std::string Shape::str() const {
  std::string out = "[";
  for (int i = 0; i < rank_; ++i) out += (i ? ", " : "") + std::to_string(dims_[static_cast<std::size_t>(i)]);
  return out + "]";
}

}  // namespace hernav::nn
