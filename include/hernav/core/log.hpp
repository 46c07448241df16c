// Messages to the user on stderr. stdout is kept for results (JSON, resolved configs).
#pragma once
#include <string>

#include "hernav/core/error.hpp"

namespace hernav::log {

enum class Level { quiet = 0, info = 1, debug = 2 };
void set_level(Level level);
Level level();

void write(Level level, const std::string& line);

template <class... Parts>
void info(Parts&&... parts) {
  if (level() >= Level::info) write(Level::info, cat(std::forward<Parts>(parts)...));
}
template <class... Parts>
void debug(Parts&&... parts) {
  if (level() >= Level::debug) write(Level::debug, cat(std::forward<Parts>(parts)...));
}
template <class... Parts>
void warn(Parts&&... parts) {
  write(Level::quiet, "warning: " + cat(std::forward<Parts>(parts)...));
}

}  // namespace hernav::log
