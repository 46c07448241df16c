// The git revision hernav was built from, so a report names the code it came from, even when the
// binary runs after the checkout has moved on or outside it.
#pragma once
#include <string>

namespace hernav {

// `git describe --always --dirty` of the source tree at build time; "unknown" outside a checkout.
std::string source_revision();

}  // namespace hernav
