#include "hernav/plot/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"

namespace hernav::plot {
namespace {

const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// The plotting area inside the margins, and the mapping of data into it.
struct Frame {
  cv::Rect area;
  double x0, x1, y0, y1;  // log10 of the data on a log axis
  bool log_y;
  bool log_x = false;
  double ty(double y) const { return log_y ? std::log10(std::max(y, 1e-300)) : y; }
  double tx(double x) const { return log_x ? std::log10(std::max(x, 1e-300)) : x; }
  cv::Point2d to_pixel(double x, double y) const {
    const double fx = x1 > x0 ? (tx(x) - x0) / (x1 - x0) : 0.5;
    const double fy = y1 > y0 ? (ty(y) - y0) / (y1 - y0) : 0.5;
    return {area.x + fx * area.width, area.y + area.height - fy * area.height};
  }
};


std::string format_tick(double v) {
  char buffer[32];
  if (v != 0 && (std::abs(v) >= 1e5 || std::abs(v) < 1e-3))
    std::snprintf(buffer, sizeof buffer, "%.0e", v);
  else
    std::snprintf(buffer, sizeof buffer, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buffer;
}

void put_text(cv::Mat& image, const std::string& text, cv::Point at, double scale, bool centred = false,
              const cv::Scalar& color = kInk) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  if (centred) at.x -= size.width / 2;
  cv::putText(image, text, at, kFont, scale, color, 1, cv::LINE_AA);
}

void draw_axes(cv::Mat& image, const Frame& f, const std::string& title, const std::string& x_label,
               const std::string& y_label, bool x_ticks) {
  put_text(image, title, {image.cols / 2, 28}, 0.6, true);
  if (x_ticks)
    for (const double x : f.log_x ? log_ticks(f.x0, f.x1) : nice_ticks(f.x0, f.x1)) {
      const cv::Point2d p = f.to_pixel(x, f.log_y ? std::pow(10.0, f.y0) : f.y0);
      cv::line(image, {int(p.x), f.area.y}, {int(p.x), f.area.y + f.area.height}, kGrid, 1);
      put_text(image, format_tick(x), {int(p.x), f.area.y + f.area.height + 18}, 0.4, true);
    }
  for (const double y : f.log_y ? log_ticks(f.y0, f.y1) : nice_ticks(f.y0, f.y1)) {
    const cv::Point2d p = f.to_pixel(f.x0, y);
    cv::line(image, {f.area.x, int(p.y)}, {f.area.x + f.area.width, int(p.y)}, kGrid, 1);
    int baseline = 0;
    const std::string text = format_tick(y);
    const cv::Size size = cv::getTextSize(text, kFont, 0.4, 1, &baseline);
    put_text(image, text, {f.area.x - size.width - 6, int(p.y) + 4}, 0.4);
  }
  cv::rectangle(image, f.area, kInk, 1);
  put_text(image, x_label, {f.area.x + f.area.width / 2, image.rows - 12}, 0.5, true);
  // The y label reads bottom-up: draw it horizontally and rotate.
  if (!y_label.empty()) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(y_label, kFont, 0.5, 1, &baseline);
    cv::Mat label(size.height + 8, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(label, y_label, {2, size.height + 2}, kFont, 0.5, kInk, 1, cv::LINE_AA);
    cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int top = std::max(0, f.area.y + f.area.height / 2 - label.rows / 2);
    if (top + label.rows <= image.rows && label.cols + 4 <= image.cols) label.copyTo(image(cv::Rect(4, top, label.cols, label.rows)));
  }
}

void draw_legend(cv::Mat& image, const Frame& f, const std::vector<std::pair<std::string, cv::Scalar>>& entries) {
  // As wide as the longest name, in a white box, so the legend stays readable over the curves.
  int text = 0;
  for (const auto& entry : entries) {
    int baseline = 0;
    text = std::max(text, cv::getTextSize(entry.first, kFont, 0.42, 1, &baseline).width);
  }
  const int width = std::min(f.area.width - 8, std::max(172, text + 40));
  const cv::Rect box(f.area.x + f.area.width - width - 4, f.area.y + 4, width, 18 * static_cast<int>(entries.size()) + 6);
  cv::rectangle(image, box, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(image, box, kGrid, 1);
  int y = f.area.y + 16;
  for (const auto& [name, color] : entries) {
    const int x = box.x + 6;
    cv::line(image, {x, y - 4}, {x + 22, y - 4}, color, 2, cv::LINE_AA);
    put_text(image, name, {x + 28, y}, 0.42);
    y += 18;
  }
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target_count) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / std::max(1, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) ticks.push_back(t);
  return ticks;
}

std::vector<double> log_ticks(double lo, double hi) {
  const double a = std::pow(10.0, lo), b = std::pow(10.0, hi);
  std::vector<double> ticks;
  for (int k = static_cast<int>(std::floor(lo)); k <= static_cast<int>(std::ceil(hi)); ++k)
    for (const double m : {1.0, 2.0, 5.0}) {
      const double t = m * std::pow(10.0, k);
      if (t >= a * (1 - 1e-9) && t <= b * (1 + 1e-9)) ticks.push_back(t);
    }
  if (ticks.size() >= 3) return ticks;
  // Less than a decade: round linear steps (0.2, 0.3, ...) read better than two labels.
  std::vector<double> linear;
  for (const double t : nice_ticks(a, b))
    if (t > 0) linear.push_back(t);
  return linear.size() >= 2 ? linear : ticks;
}

cv::Scalar palette(int i) {
  static const cv::Scalar colors[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},  {40, 39, 214},
                                      {189, 103, 148}, {75, 86, 140}, {194, 119, 227}, {127, 127, 127}};
  return colors[static_cast<std::size_t>(i) % (sizeof colors / sizeof colors[0])];
}

void write_png(const std::filesystem::path& png, const cv::Mat& image) {
  // Full compression: figures are small and often committed (experiments/), so bytes matter more
  // than time. Encoded in memory, then written atomically: a failed write (a full disk) keeps the
  // previous file and says why.
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 9})) fail(png.string(), ": cannot encode PNG");
  write_file_atomic(png, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

cv::Mat LinePlot::draw() const {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  Frame f{cv::Rect(78, 44, width - 104, height - 100), 0, 1, 0, 1, log_y, log_x};
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i]) || (log_y && s.y[i] <= 0) || (log_x && s.x[i] <= 0)) continue;
      x0 = std::min(x0, f.tx(s.x[i])), x1 = std::max(x1, f.tx(s.x[i]));
      y0 = std::min(y0, f.ty(s.y[i])), y1 = std::max(y1, f.ty(s.y[i]));
    }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (std::isfinite(y_min)) y0 = f.ty(y_min);
  if (std::isfinite(y_max)) y1 = f.ty(y_max);
  if (y1 <= y0) y1 = y0 + 1;
  if (x1 <= x0) x1 = x0 + 1;
  if (log_x) x0 -= 0.05 * (x1 - x0), x1 += 0.05 * (x1 - x0);  // whiskers at the ends stay inside
  const double pad = 0.04 * (y1 - y0);
  f.x0 = x0, f.x1 = x1, f.y0 = y0 - (std::isfinite(y_min) ? 0 : pad), f.y1 = y1 + (std::isfinite(y_max) ? 0 : pad);
  draw_axes(image, f, title, x_label, y_label, true);
  std::vector<std::pair<std::string, cv::Scalar>> legend;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    // Whiskers of series at the same x side by side, 5 px apart, centred on the point.
    const int shift = int(5 * (double(k) - double(series.size() - 1) / 2));
    std::vector<cv::Point> run;
    const auto flush = [&] {
      if (run.size() == 1) cv::circle(image, run[0], 2, s.color, cv::FILLED, cv::LINE_AA);
      if (run.size() > 1) cv::polylines(image, run, false, s.color, 2, cv::LINE_AA);
      run.clear();
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i]) || (log_y && s.y[i] <= 0) || (log_x && s.x[i] <= 0)) {
        flush();
        continue;
      }
      const cv::Point2d p = f.to_pixel(s.x[i], s.y[i]);
      run.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
      if (i < s.low.size() && i < s.high.size() && std::isfinite(s.low[i]) && std::isfinite(s.high[i])) {
        const cv::Point2d lo = f.to_pixel(s.x[i], s.low[i]), hi = f.to_pixel(s.x[i], s.high[i]);
        const int x = int(std::lround(p.x)) + shift;
        // Axis-parallel: crisp without anti-aliasing.
        cv::line(image, {x, int(lo.y)}, {x, int(hi.y)}, s.color, 1, cv::LINE_8);
        for (const auto& end : {lo, hi}) cv::line(image, {x - 4, int(end.y)}, {x + 4, int(end.y)}, s.color, 1, cv::LINE_8);
        cv::circle(image, run.back(), 3, s.color, cv::FILLED, cv::LINE_AA);
      }
    }
    flush();
    legend.emplace_back(s.name, s.color);
  }
  if (series.size() > 1 || (!series.empty() && !series[0].name.empty())) draw_legend(image, f, legend);
  return image;
}

void LinePlot::save(const std::filesystem::path& png) const { write_png(png, draw()); }

cv::Mat BarPlot::draw() const {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double top = 0;
  for (const auto& b : bars) top = std::max(top, b.value);
  if (top <= 0) top = 1;
  Frame f{cv::Rect(78, 44, width - 104, height - 100), 0, double(std::max<std::size_t>(1, bars.size())), 0, top * 1.05,
          false};
  draw_axes(image, f, title, x_label, y_label, false);
  const double slot = double(f.area.width) / double(std::max<std::size_t>(1, bars.size()));
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const cv::Point2d base = f.to_pixel(double(i), 0), tip = f.to_pixel(double(i), bars[i].value);
    const int gap = slot > 6 ? std::max(1, int(slot * 0.15)) : 0;
    cv::rectangle(image, cv::Point(int(base.x) + gap, int(tip.y)), cv::Point(int(base.x + slot) - gap, int(base.y)),
                  bars[i].color, cv::FILLED);
    if (bars.size() <= 12 && !bars[i].label.empty())
      put_text(image, bars[i].label, {int(base.x + slot / 2), f.area.y + f.area.height + 18}, 0.42, true);
  }
  if (!legend.empty()) draw_legend(image, f, legend);
  return image;
}

void BarPlot::save(const std::filesystem::path& png) const { write_png(png, draw()); }

}  // namespace hernav::plot
