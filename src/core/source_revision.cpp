#include "hernav/core/source_revision.hpp"

#include <cstdio>

namespace hernav {

std::string source_revision() {
  const std::string command = std::string("git -C '") + HERNAV_SOURCE_DIR + "' describe --always --dirty 2>/dev/null";
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[128];
    while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
    pclose(pipe);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

}  // namespace hernav
