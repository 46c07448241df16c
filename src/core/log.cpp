#include "hernav/core/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

#include "hernav/core/mpi.hpp"

namespace hernav::log {
namespace {
std::atomic<int> current_level{static_cast<int>(Level::info)};
std::mutex write_mutex;
}  // namespace

void set_level(Level l) { current_level = static_cast<int>(l); }
Level level() { return static_cast<Level>(current_level.load()); }

void write(Level l, const std::string& line) {
  if (l != Level::quiet && mpi::rank() != 0) return;  // under MPI rank 0 alone reports; warnings from all
  std::lock_guard<std::mutex> lock(write_mutex);
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

}  // namespace hernav::log
