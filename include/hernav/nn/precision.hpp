// Which arithmetic the networks' products run in. fp32: Eigen everywhere (portable, and the
// reference the tests compare against). bf16: the products' operands (and the autoencoder's
// activations between layers, nn/bf16.hpp) in bfloat16 with fp32 accumulation, through oneDNN
// on AMX or AVX512-BF16; master weights, weight gradients, Adam and the losses stay fp32.
// `auto` picks bf16 wherever the CPU has bf16 products and fp32 elsewhere, per instruction-set
// class as measured (experiments/bf16/, "auto per CPU class"): AMX and AVX512-BF16 bf16, AVX-512
// and AVX2 (no bf16 products) fp32. The top-level config key `precision` chooses.
#pragma once
#include <string>
#include <type_traits>

#include "hernav/core/config_schema.hpp"
#include "hernav/core/error.hpp"

namespace hernav::nn {

enum class Precision { automatic, fp32, bf16 };
constexpr auto enum_names(Precision) {
  return config::names<Precision>(
      {{Precision::automatic, "auto"}, {Precision::fp32, "fp32"}, {Precision::bf16, "bf16"}});
}

// The instruction set oneDNN dispatches to on this CPU ("avx512_core_amx", "avx2", ...), as
// capped by ONEDNN_MAX_CPU_ISA.
std::string cpu_isa();
// Whether that instruction set has bf16 dot products (AVX512-BF16 or AMX), and AMX tiles.
// ISA values are bit masks: a set includes another when it has all its bits.
bool cpu_has_bf16();
bool cpu_has_amx();

// The precision a run uses: `automatic` becomes bf16 where the CPU has bf16 products (AMX or
// AVX512-BF16), else fp32; bf16 on a CPU without them is an Error (one line naming the
// instruction set), never an illegal instruction.
Precision resolve_precision(Precision requested);
// The precision to run a trained run's networks in here: the one it recorded where this CPU can
// (bf16 where it has bf16 products), else fp32, the same numbers rounded less.
Precision inference_precision(Precision recorded);

// Which library runs the autoencoder's convolutions in fp32 (bf16 runs them on oneDNN always).
// eigen: hernav's im2col GEMMs (nn/conv.hpp), the reference the tests compare against, the same
// bits on any thread count. onednn: oneDNN's JIT convolutions on NHWC activations (nn/nhwc.hpp),
// the bf16 path's primitives in fp32; their weight gradients sum over the batch in an order that
// depends on the thread count, as bf16's do. `auto` picks per instruction-set class as measured
// (experiments/nn-speed/, "oneDNN's fp32 convolutions"): onednn on AVX2, eigen on the classes
// not measured yet. Only train-ae and `hernav bench nn` train or time with it; the frozen encoder
// that feeds the agent encodes fp32 on Eigen everywhere, so every place that encodes agrees.
// The top-level config key `conv_library` chooses.
enum class ConvLibrary { automatic, eigen, onednn };
constexpr auto enum_names(ConvLibrary) {
  return config::names<ConvLibrary>(
      {{ConvLibrary::automatic, "auto"}, {ConvLibrary::eigen, "eigen"}, {ConvLibrary::onednn, "onednn"}});
}
ConvLibrary resolve_conv_library(ConvLibrary requested);

// For a layer's set_precision: whether it runs bf16, failing on an unresolved precision or on
// bf16 for a layer that is not float.
template <class T>
bool checked_bf16(const char* layer, Precision precision) {
  if (precision == Precision::automatic) fail(layer, ": resolve the precision before setting it");
  if (precision == Precision::bf16 && !std::is_same_v<T, float>) fail(layer, ": bf16 runs float layers only");
  return precision == Precision::bf16;
}

}  // namespace hernav::nn
