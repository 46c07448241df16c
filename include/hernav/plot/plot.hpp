// Figures as PNG files, drawn with OpenCV: line plots (learning and loss curves) and bar charts
// (steps per episode, action usage). Enough axes, ticks and legend to read them without a manual.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace hernav::plot {

struct Series {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;  // NaN entries are gaps
  cv::Scalar color;       // BGR
  std::vector<double> low, high;  // optional: an interval per point, drawn as a whisker
};

struct LinePlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
  bool log_x = false;
  bool log_y = false;
  double y_min = NAN;  // NaN: from the data
  double y_max = NAN;
  int width = 900;
  int height = 520;

  cv::Mat draw() const;
  void save(const std::filesystem::path& png) const;
};

struct Bar {
  std::string label;  // shown under the bar when there are few
  double value = 0;
  cv::Scalar color;
};

struct BarPlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Bar> bars;
  std::vector<std::pair<std::string, cv::Scalar>> legend;
  int width = 900;
  int height = 520;

  cv::Mat draw() const;
  void save(const std::filesystem::path& png) const;
};

// A palette of distinguishable BGR colours.
cv::Scalar palette(int i);

// Writes a BGR image as PNG; an Error naming the file when it cannot.
void write_png(const std::filesystem::path& png, const cv::Mat& image);

// "Nice" tick positions covering [lo, hi] (1, 2, 5 x 10^k steps).
std::vector<double> nice_ticks(double lo, double hi, int target_count = 6);

// Tick positions of a log axis spanning 10^lo .. 10^hi: 1, 2, 5 x 10^k where that gives three or
// more, round linear steps (0.2, 0.3, ...) on a shorter span, so labels read like the data.
std::vector<double> log_ticks(double lo, double hi);

}  // namespace hernav::plot
