#include "hernav/nn/precision.hpp"

#include <oneapi/dnnl/dnnl.hpp>

#include "hernav/core/error.hpp"

namespace hernav::nn {

std::string cpu_isa() {
  switch (dnnl::get_effective_cpu_isa()) {
    case dnnl::cpu_isa::sse41: return "sse41";
    case dnnl::cpu_isa::avx: return "avx";
    case dnnl::cpu_isa::avx2: return "avx2";
    case dnnl::cpu_isa::avx512_core: return "avx512_core";
    case dnnl::cpu_isa::avx512_core_vnni: return "avx512_core_vnni";
    case dnnl::cpu_isa::avx512_core_bf16: return "avx512_core_bf16";
    case dnnl::cpu_isa::avx512_core_amx: return "avx512_core_amx";
    default: return "other";
  }
}

namespace {

bool isa_includes(dnnl::cpu_isa wanted) {
  const auto have = static_cast<unsigned>(dnnl::get_effective_cpu_isa()), bits = static_cast<unsigned>(wanted);
  return (have & bits) == bits;
}

}  // namespace

bool cpu_has_bf16() { return isa_includes(dnnl::cpu_isa::avx512_core_bf16); }
bool cpu_has_amx() { return isa_includes(dnnl::cpu_isa::avx512_core_amx); }

Precision resolve_precision(Precision requested) {
  if (requested == Precision::fp32) return Precision::fp32;
  if (requested == Precision::automatic) return cpu_has_bf16() ? Precision::bf16 : Precision::fp32;
  if (!cpu_has_bf16())
    fail("precision: bf16 needs a CPU with AVX512-BF16 or AMX; this one runs ", cpu_isa(),
         " (use precision: fp32, or auto to choose)");
  return Precision::bf16;
}

Precision inference_precision(Precision recorded) {
  return recorded == Precision::fp32 || !cpu_has_bf16() ? Precision::fp32 : Precision::bf16;
}

ConvLibrary resolve_conv_library(ConvLibrary requested) {
  if (requested != ConvLibrary::automatic) return requested;
  // Measured faster on AVX2 only (experiments/nn-speed/); AVX-512 and the bf16 classes keep the
  // reference until they are measured.
  return dnnl::get_effective_cpu_isa() == dnnl::cpu_isa::avx2 ? ConvLibrary::onednn : ConvLibrary::eigen;
}

}  // namespace hernav::nn
