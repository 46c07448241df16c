#include "dnnl_engine.hpp"

#include <omp.h>

#include <cstdlib>
#include <memory>

#include "hernav/core/error.hpp"

namespace hernav::nn {

using dnnl::memory;

dnnl::engine& dnnl_engine() {
  static dnnl::engine engine(dnnl::engine::kind::cpu, 0);
  return engine;
}

dnnl::stream& dnnl_stream() {
  thread_local dnnl::stream stream(dnnl_engine());  // one per thread: the update's two forward passes run side by side
  return stream;
}

int dnnl_threads() { return omp_in_parallel() ? 1 : omp_get_max_threads(); }

memory::dims dnnl_dims(const Shape& s) {
  if (s.rank() != 4) fail("oneDNN: expected an (N, C, H, W) tensor, got ", s.str());
  return {s[0], s[1], s[2], s[3]};
}

memory::desc fp32_nchw(const Shape& s) {
  return memory::desc(dnnl_dims(s), memory::data_type::f32, memory::format_tag::nchw);
}

memory memory_of(const memory::desc& desc, const void* data) {
  return memory(desc, dnnl_engine(), const_cast<void*>(data));
}

memory thread_scratchpad(const memory::desc& desc) {
  struct Buffer {
    std::unique_ptr<void, decltype(&std::free)> data{nullptr, &std::free};
    std::size_t size = 0;
  };
  thread_local Buffer buffer;
  const std::size_t size = desc.get_size();
  if (size > buffer.size) {
    constexpr std::size_t page = 4096;  // the alignment oneDNN gives its own scratchpads
    buffer.data.reset();
    buffer.data.reset(std::aligned_alloc(page, (size + page - 1) / page * page));
    if (!buffer.data) fail("bf16: cannot allocate ", size, " bytes of scratch memory");
    buffer.size = size;
  }
  return memory_of(desc, buffer.data.get());
}

}  // namespace hernav::nn
