// Linked into every test program: the tests compute in the floating-point mode hernav's main()
// sets (subnormals flushed to zero), before any test or thread starts.
#include "hernav/core/float_mode.hpp"

namespace {
[[maybe_unused]] const bool flushed = (hernav::flush_subnormals_to_zero(), true);
}  // namespace
