#include "hernav/nn/gemm_bf16.hpp"

#include <map>
#include <mutex>
#include <tuple>
#include <vector>

#include "dnnl_engine.hpp"
#include "hernav/core/error.hpp"

namespace hernav::nn {

using dnnl::memory;

namespace {

// A column-major (rows x cols) matrix with leading dimension ld, or its transpose, as oneDNN's
// row-major view of op(M)^T: dims (cols of op(M), rows of op(M)).
struct View {
  memory::dims dims, strides;
};
View transposed_view(bool transposed, long rows, long cols, long ld) {
  // op(M) is rows x cols. Not transposed, M(i, j) sits at i + j ld; op(M)^T(j, i) is that.
  // Transposed, M is cols x rows and op(M)(i, j) = M(j, i) sits at j + i ld.
  if (!transposed) return {{cols, rows}, {ld, 1}};
  return {{cols, rows}, {1, ld}};
}

// The matmuls made so far, by shape and thread count (a primitive keeps the thread count it was
// made with): making a primitive descriptor costs tens of microseconds, the order of an LSTM
// step's product.
// Their scratch memory is the calling thread's (thread_scratchpad), so that two threads may run
// one matmul at once (the update's two forward passes do): oneDNN's own is one buffer for all.
using Key = std::tuple<memory::dims, memory::dims, memory::dims, memory::dims, memory::dims, memory::dims, bool, int>;
struct Made {
  dnnl::matmul product;
  memory::desc scratchpad;
};
std::mutex matmuls_mutex;
std::map<Key, Made> matmuls;

dnnl::primitive_attr attributes(float beta) {
  dnnl::primitive_attr attr;
  attr.set_scratchpad_mode(dnnl::scratchpad_mode::user);
  if (beta != 0.0f) {
    dnnl::post_ops add;
    add.append_sum(1.0f);
    attr.set_post_ops(add);
  }
  return attr;
}

}  // namespace

void gemm_bf16(bool ta, bool tb, long m, long n, long k, const bfloat16* a, long lda, const bfloat16* b, long ldb,
               float beta, float* c, long ldc) {
  if (beta != 0.0f && beta != 1.0f) fail("gemm_bf16: beta must be 0 or 1, got ", beta);
  if (m == 0 || n == 0) return;
  // Column-major C = op(A) op(B) is row-major C^T = op(B)^T op(A)^T: oneDNN's src is op(B)^T
  // (n x k), its weights op(A)^T (k x m), its dst C^T (n x m).
  const View src = transposed_view(tb, k, n, ldb), weights = transposed_view(ta, m, k, lda);
  const memory::desc src_desc(src.dims, memory::data_type::bf16, src.strides);
  const memory::desc weights_desc(weights.dims, memory::data_type::bf16, weights.strides);
  const memory::desc dst_desc({n, m}, memory::data_type::f32, memory::dims{ldc, 1});
  Made product;
  {
    const std::lock_guard<std::mutex> lock(matmuls_mutex);
    const Key key{src.dims, src.strides, weights.dims, weights.strides, {n, m}, {ldc, 1}, beta != 0.0f, dnnl_threads()};
    auto it = matmuls.find(key);
    if (it == matmuls.end()) {
      const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(src_desc, weights_desc, dst_desc), attributes(beta),
                                            dnnl_engine());
      it = matmuls.emplace(key, Made{dnnl::matmul(pd), pd.scratchpad_desc()}).first;
    }
    product = it->second;
  }
  product.product.execute(dnnl_stream(), {{DNNL_ARG_SRC, memory_of(src_desc, b)},
                                          {DNNL_ARG_WEIGHTS, memory_of(weights_desc, a)},
                                          {DNNL_ARG_DST, memory_of(dst_desc, c)},
                                          {DNNL_ARG_SCRATCHPAD, thread_scratchpad(product.scratchpad)}});
  dnnl_stream().wait();
}

struct Bf16Product::Primitives {
  dnnl::matmul product;
  memory::desc src, dst, user_weights;
  memory::desc scratchpad;  // the calling thread's scratch memory, as gemm_bf16's matmuls
  memory weights;
  dnnl::reorder pack;
};

Bf16Product::Bf16Product(bool ta, long m, long n, long k, float beta)
    : p_(std::make_unique<Primitives>()), n_(n), threads_(dnnl_threads()) {
  if (beta != 0.0f && beta != 1.0f) fail("bf16 product: beta must be 0 or 1, got ", beta);
  // As in gemm_bf16: src op(B)^T (n x k), weights op(A)^T (k x m), dst C^T (n x m).
  const View weights = transposed_view(ta, m, k, ta ? k : m);
  p_->src = memory::desc({n, k}, memory::data_type::bf16, memory::dims{k, 1});
  p_->dst = memory::desc({n, m}, memory::data_type::f32, memory::dims{m, 1});
  p_->user_weights = memory::desc(weights.dims, memory::data_type::f32, weights.strides);
  const memory::desc any_weights(weights.dims, memory::data_type::bf16, memory::format_tag::any);
  const dnnl::matmul::primitive_desc pd(dnnl::matmul::desc(p_->src, any_weights, p_->dst), attributes(beta),
                                        dnnl_engine());
  p_->product = dnnl::matmul(pd);
  p_->scratchpad = pd.scratchpad_desc();
  p_->weights = memory(pd.weights_desc(), dnnl_engine());
  const memory user(p_->user_weights, dnnl_engine(), DNNL_MEMORY_NONE);
  p_->pack = dnnl::reorder(user, p_->weights);
}

Bf16Product::~Bf16Product() = default;

bool Bf16Product::fits(long n) const { return n == n_ && threads_ == dnnl_threads(); }

void Bf16Product::pack(const float* a) {
  memory user = memory_of(p_->user_weights, a);
  p_->pack.execute(dnnl_stream(), user, p_->weights);
  dnnl_stream().wait();
}

void Bf16Product::run(const bfloat16* b, float* c) {
  p_->product.execute(dnnl_stream(), {{DNNL_ARG_SRC, memory_of(p_->src, b)},
                                      {DNNL_ARG_WEIGHTS, p_->weights},
                                      {DNNL_ARG_DST, memory_of(p_->dst, c)},
                                      {DNNL_ARG_SCRATCHPAD, thread_scratchpad(p_->scratchpad)}});
  dnnl_stream().wait();
}

Bf16Product& product_for(std::vector<std::unique_ptr<Bf16Product>>& made, bool ta, long m, long n, long k,
                         float beta) {
  for (auto& p : made)
    if (p->fits(n)) return *p;
  std::erase_if(made, [&](const auto& p) { return p->fits_shape(n); });  // made for another thread count
  made.push_back(std::make_unique<Bf16Product>(ta, m, n, k, beta));
  return *made.back();
}

}  // namespace hernav::nn
