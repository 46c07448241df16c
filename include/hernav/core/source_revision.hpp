// The git revision of the source tree hernav was built from, so a report names the code it came from.
#pragma once
#include <string>

namespace hernav {

// `git describe --always --dirty` in the source tree; "unknown" outside a checkout.
std::string source_revision();

}  // namespace hernav
