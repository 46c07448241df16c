// The products of the dense and LSTM layers in bf16 (nn/precision.hpp): nn::gemm's column-major
// C = op(A) op(B) + beta C with bf16 operands (nn/bf16.hpp), fp32 accumulation and an fp32 C,
// run by oneDNN's matmul (AMX or AVX512-BF16). The layers round their weights to bf16 once per
// pass and their activations per product.
#pragma once
#include <memory>
#include <vector>

#include "hernav/nn/bf16.hpp"

namespace hernav::nn {

// beta is 0 (C is overwritten) or 1 (added to).
void gemm_bf16(bool transpose_a, bool transpose_b, long m, long n, long k, const bfloat16* a, long lda,
               const bfloat16* b, long ldb, float beta, float* c, long ldc);

// The same product for one shape with A - a layer's weights - packed once (per pass) into the
// layout oneDNN's kernels read: AMX wants it blocked and pair-interleaved, and gemm_bf16, which
// packs it on every call, spent more time on that than on an LSTM step's product. B is plain
// (k x n, column-major with leading dimension k), C column-major (m x n, leading dimension m).
class Bf16Product {
 public:
  Bf16Product(bool transpose_a, long m, long n, long k, float beta);
  ~Bf16Product();
  Bf16Product(const Bf16Product&) = delete;
  Bf16Product& operator=(const Bf16Product&) = delete;

  // For this n and the current thread count (a primitive keeps the one it was made with).
  bool fits(long n) const;
  bool fits_shape(long n) const { return n == n_; }
  // A, fp32 and column-major (m x k, or k x m when transposed, with no gaps between columns),
  // rounded to bf16 into the packed layout.
  void pack(const float* a);
  void run(const bfloat16* b, float* c);

 private:
  struct Primitives;  // oneDNN's, in gemm_bf16.cpp
  std::unique_ptr<Primitives> p_;
  long n_;
  int threads_;
};

// The product of this n among those made so far, made the first time it is met (an LSTM's
// batches differ between acting and learning) or the thread count changes.
Bf16Product& product_for(std::vector<std::unique_ptr<Bf16Product>>& made, bool transpose_a, long m, long n, long k,
                         float beta);

}  // namespace hernav::nn
