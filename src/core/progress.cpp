#include "hernav/core/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "hernav/core/log.hpp"
#include "hernav/core/mpi.hpp"

namespace hernav {
namespace {
std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%02ld:%02ld", s / 60, s % 60);
  return buffer;
}
}  // namespace

Progress::Progress(std::string label, std::int64_t total, std::int64_t start)
    : label_(std::move(label)),
      total_(total),
      start_(start),
      done_(start),
      began_(std::chrono::steady_clock::now()),
      last_draw_(began_),
      terminal_(isatty(STDERR_FILENO) != 0) {}

Progress::~Progress() {
  if (!finished_ && done_ > start_) finish();
}

void Progress::update(std::int64_t done, const std::vector<std::pair<std::string, double>>& figures) {
  done_ = done;
  if (!figures.empty()) figures_ = figures;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (since >= (terminal_ ? 0.2 : 10.0) && done_ < total_) {  // finish() draws the last line
    last_draw_ = now;
    draw(false);
  }
}

void Progress::finish() {
  finished_ = true;
  draw(true);
}

void Progress::draw(bool final_line) {
  if (log::level() < log::Level::info || mpi::rank() != 0) return;  // under MPI rank 0 alone draws
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - began_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_ - start_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : NAN;
  const double fraction = total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  const int width = 24;
  const int filled = static_cast<int>(std::lround(fraction * width));
  std::string bar(static_cast<std::size_t>(std::max(0, std::min(width, filled))), '#');
  bar.resize(width, '.');
  std::string line = label_ + " [" + bar + "] " + std::to_string(done_) + "/" + std::to_string(total_);
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "  %.1f/s  %s %s", rate, final_line ? "took" : "eta",
                format_duration(final_line ? elapsed : eta).c_str());
  line += buffer;
  for (const auto& [name, value] : figures_) {
    // A figure not measured yet (a validation before the first evaluation) is NaN: shown as a dash.
    if (std::isfinite(value))
      std::snprintf(buffer, sizeof buffer, "  %s %.4g", name.c_str(), value);
    else
      std::snprintf(buffer, sizeof buffer, "  %s \u2013", name.c_str());
    line += buffer;
  }
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s%s", line.c_str(), final_line ? "\n" : "");
    std::fflush(stderr);
  } else {
    log::write(log::Level::info, line);
  }
}

}  // namespace hernav
