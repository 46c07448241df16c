#include <gtest/gtest.h>

#include <cmath>

#include "hernav/report/plot.hpp"

namespace hernav::report {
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

TEST(BarPlot, BarHeightsFollowValues) {
  BarPlot plot;
  plot.bars = {{"a", 1.0, palette(2)}, {"b", 3.0, palette(3)}};
  const cv::Mat image = plot.draw();
  EXPECT_GT(count_colour(image, palette(3)), 2 * count_colour(image, palette(2)));
}

}  // namespace
}  // namespace hernav::report
