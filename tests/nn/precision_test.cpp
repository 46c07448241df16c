// What `precision: auto` and a trained run's recorded precision become on this CPU: bf16 exactly
// where the CPU has bf16 products (AMX or AVX512-BF16; CI runs this with oneDNN capped at AVX2 too).
#include <gtest/gtest.h>

#include <string>

#include "hernav/core/error.hpp"
#include "hernav/nn/precision.hpp"

namespace hernav::nn {
namespace {

TEST(Precision, AutoIsBf16ExactlyWhereTheCpuHasBf16Products) {
  const Precision bf16_or_fp32 = cpu_has_bf16() ? Precision::bf16 : Precision::fp32;
  EXPECT_EQ(resolve_precision(Precision::automatic), bf16_or_fp32) << cpu_isa();
  EXPECT_EQ(resolve_precision(Precision::fp32), Precision::fp32);
  if (cpu_has_amx()) {
    EXPECT_TRUE(cpu_has_bf16());  // AMX's instruction set includes AVX512-BF16
  }
  if (cpu_has_bf16()) {
    EXPECT_EQ(resolve_precision(Precision::bf16), Precision::bf16);
  } else {
    try {
      resolve_precision(Precision::bf16);
      FAIL() << "expected an Error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(cpu_isa()), std::string::npos) << e.what();
    }
  }
}

TEST(Precision, ARunTrainedInBf16RunsHereInWhatThisCpuCan) {
  const Precision bf16_or_fp32 = cpu_has_bf16() ? Precision::bf16 : Precision::fp32;
  EXPECT_EQ(inference_precision(Precision::bf16), bf16_or_fp32);
  EXPECT_EQ(inference_precision(Precision::automatic), bf16_or_fp32);
  EXPECT_EQ(inference_precision(Precision::fp32), Precision::fp32);
}

}  // namespace
}  // namespace hernav::nn
