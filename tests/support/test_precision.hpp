// The precision the tests that train networks run in: HERNAV_TEST_PRECISION (fp32, bf16 or auto;
// fp32 when unset), resolved for this CPU; and the library of the autoencoder's fp32
// convolutions: HERNAV_TEST_CONV_LIBRARY (eigen, onednn or auto; eigen when unset). CI runs those
// tests as they are, with bf16, and with both on auto on a CPU capped at AVX2 (.ci/run: fp32 with
// the convolutions on oneDNN), so each path keeps passing the same resume, thread-count and
// learning tests.
#pragma once
#include <cstdlib>
#include <string>

#include "hernav/core/config_schema.hpp"
#include "hernav/core/error.hpp"
#include "hernav/nn/precision.hpp"

namespace hernav::test {

inline nn::Precision precision() {
  const char* word = std::getenv("HERNAV_TEST_PRECISION");
  if (!word || !*word) return nn::Precision::fp32;
  const auto named = config::from_name<nn::Precision>(word);
  if (!named) fail("HERNAV_TEST_PRECISION: expected fp32, bf16 or auto, got '", word, "'");
  return nn::resolve_precision(*named);
}

inline nn::ConvLibrary conv_library() {
  const char* word = std::getenv("HERNAV_TEST_CONV_LIBRARY");
  if (!word || !*word) return nn::ConvLibrary::eigen;
  const auto named = config::from_name<nn::ConvLibrary>(word);
  if (!named) fail("HERNAV_TEST_CONV_LIBRARY: expected eigen, onednn or auto, got '", word, "'");
  return nn::resolve_conv_library(*named);
}

}  // namespace hernav::test
