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

// The option an environment variable names, or `unset` when it is empty or not set.
template <config::NamedEnum E>
E named_in_environment(const char* variable, E unset) {
  const char* word = std::getenv(variable);
  if (!word || !*word) return unset;
  const auto named = config::from_name<E>(word);
  if (!named) fail(variable, ": expected one of {", config::words_of<E>(), "}, got '", word, "'");
  return *named;
}

inline nn::Precision precision() {
  return nn::resolve_precision(named_in_environment("HERNAV_TEST_PRECISION", nn::Precision::fp32));
}

inline nn::ConvLibrary conv_library() {
  return nn::resolve_conv_library(named_in_environment("HERNAV_TEST_CONV_LIBRARY", nn::ConvLibrary::eigen));
}

}  // namespace hernav::test
