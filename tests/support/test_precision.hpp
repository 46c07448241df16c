// The precision the tests that train networks run in: HERNAV_TEST_PRECISION (fp32, bf16 or auto;
// fp32 when unset), resolved for this CPU. CI runs those tests as they are, with bf16, and with
// auto on a CPU capped at AVX2 (.ci/run), so each precision keeps passing the same resume,
// thread-count and learning tests.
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

}  // namespace hernav::test
