#include "hernav/core/source_revision.hpp"

namespace hernav {

// Written at build time by cmake/HernavRevision.cmake.
std::string source_revision() {
  return
#include "source_revision.inc"
      ;
}

}  // namespace hernav
