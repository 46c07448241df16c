#include <gtest/gtest.h>

#include <cmath>

#include "hernav/plot/plot.hpp"

namespace hernav::plot {
namespace {

TEST(NiceTicks, CoverTheRangeWithRoundSteps) {
  const auto ticks = nice_ticks(0.0, 1.0, 5);
  ASSERT_FALSE(ticks.empty());
  EXPECT_DOUBLE_EQ(ticks.front(), 0.0);
  EXPECT_NEAR(ticks.back(), 1.0, 1e-12);
  EXPECT_NEAR(ticks[1] - ticks[0], 0.2, 1e-12);
  const auto big = nice_ticks(0, 15000, 6);
  EXPECT_NEAR(big[1] - big[0], 5000, 1e-9);
}

// A scaling curve from 10 to 100 rooms labels both ends, not 20, 40, ... 100.
TEST(LogTicks, DecadesGetOneTwoFiveAndShortSpansRoundSteps) {
  const auto rooms = log_ticks(std::log10(9.0), std::log10(110.0));
  EXPECT_EQ(rooms, (std::vector<double>{10, 20, 50, 100}));
  const auto wide = log_ticks(std::log10(8.0), std::log10(1200.0));
  EXPECT_EQ(wide.front(), 10);
  EXPECT_EQ(wide.back(), 1000);
  const auto short_span = log_ticks(std::log10(0.25), std::log10(0.85));
  ASSERT_GE(short_span.size(), 3u);
  EXPECT_NEAR(short_span[1] - short_span[0], 0.1, 1e-12);
}

// Counts pixels of one colour: a series must leave its colour on the canvas.
int count_colour(const cv::Mat& image, const cv::Scalar& c) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const auto p = image.at<cv::Vec3b>(y, x);
      n += p[0] == c[0] && p[1] == c[1] && p[2] == c[2];
    }
  return n;
}

TEST(LinePlot, DrawsEverySeriesAndSkipsGaps) {
  LinePlot plot;
  plot.title = "loss";
  Series a{"train", {0, 1, 2, 3}, {4, 3, 2, 1}, palette(0)};
  Series b{"val", {0, 1, 2, 3}, {NAN, 3.5, NAN, 1.5}, palette(1)};
  plot.series = {a, b};
  const cv::Mat image = plot.draw();
  EXPECT_EQ(image.cols, 900);
  EXPECT_GT(count_colour(image, palette(0)), 200);  // a line across the plot
  EXPECT_GT(count_colour(image, palette(1)), 10);   // dots and the legend
  plot.log_y = true;
  EXPECT_GT(count_colour(plot.draw(), palette(0)), 200);
}

// Pixels of colour `c` in a small box around (x, y).
int count_near(const cv::Mat& image, int x, int y, const cv::Scalar& c) {
  return count_colour(image(cv::Rect(x - 3, y - 12, 7, 25)), c);
}

// 10, 100, 1000 on a log x axis: 100 sits mid-plot, and its interval's whisker is drawn there, below
// the line; on a linear axis nothing is drawn mid-plot below the line.
TEST(LinePlot, LogXAndIntervalWhiskers) {
  LinePlot plot;
  plot.y_min = 0;
  plot.y_max = 1;
  Series s{"", {10, 100, 1000}, {0.5, 0.5, 0.5}, palette(0), {0.2, 0.2, 0.2}, {0.8, 0.8, 0.8}};
  plot.series = {s};
  // The plotting area is 78 .. width - 26 across, 44 .. height - 56 down; y = 0.35 in it:
  const int mid_x = 78 + (plot.width - 104) / 2, y_035 = 44 + int(0.65 * (plot.height - 100));
  plot.log_x = true;
  EXPECT_GT(count_near(plot.draw(), mid_x, y_035, palette(0)), 5) << "the whisker at x = 100";
  plot.series[0].low.clear();
  plot.series[0].high.clear();
  EXPECT_EQ(count_near(plot.draw(), mid_x, y_035, palette(0)), 0) << "no interval, no whisker";
  plot.series = {s};
  plot.log_x = false;
  EXPECT_EQ(count_near(plot.draw(), mid_x, y_035, palette(0)), 0) << "on a linear axis 100 is near the left edge";
}

TEST(BarPlot, BarHeightsFollowValues) {
  BarPlot plot;
  plot.bars = {{"a", 1.0, palette(2)}, {"b", 3.0, palette(3)}};
  const cv::Mat image = plot.draw();
  EXPECT_GT(count_colour(image, palette(3)), 2 * count_colour(image, palette(2)));
}

}  // namespace
}  // namespace hernav::plot
