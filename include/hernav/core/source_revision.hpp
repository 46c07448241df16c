// The git revision of the source tree hernav was built from (HERNAV_SOURCE_DIR), as that tree
// stands when asked, so a report names the code it came from.
#pragma once
#include <string>

namespace hernav {

// `git describe --always --dirty` in the source tree; "unknown" outside a checkout.
std::string source_revision();

}  // namespace hernav
