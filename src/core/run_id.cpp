#include "hernav/core/run_id.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <random>

namespace hernav {

std::string new_run_id() {
  std::random_device entropy;
  const auto now = static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
  const std::uint64_t id = ((std::uint64_t(entropy()) << 32) ^ entropy()) ^ (now * 0x9e3779b97f4a7c15ull);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(id));
  return text;
}

}  // namespace hernav
