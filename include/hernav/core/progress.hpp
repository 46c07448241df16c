// A progress bar for long work: count, rate, ETA and a few named figures. On a terminal it
// redraws one line; elsewhere (CI logs, pipes) it prints a line every few seconds.
#pragma once
#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hernav {

class Progress {
 public:
  Progress(std::string label, std::int64_t total, std::int64_t start = 0);
  ~Progress();

  // Advances to `done` items; `figures` are shown beside the bar ("loss 0.031").
  void update(std::int64_t done, const std::vector<std::pair<std::string, double>>& figures = {});
  void finish();

 private:
  void draw(bool final_line);

  std::string label_;
  std::int64_t total_;
  std::int64_t start_;
  std::int64_t done_;
  std::vector<std::pair<std::string, double>> figures_;
  std::chrono::steady_clock::time_point began_;
  std::chrono::steady_clock::time_point last_draw_;
  bool terminal_;
  bool finished_ = false;
};

}  // namespace hernav
