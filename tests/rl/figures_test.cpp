// trajectories.png: one map when the evaluation stayed in one scene, the maps of several scenes
// side by side when it visited several, each with its own episodes drawn, and a legend that is
// not cut off.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "hernav/rl/figures.hpp"
#include "hernav/sim/env.hpp"
#include "hernav/sim/nav_grid.hpp"
#include "hernav/sim/top_down_map.hpp"
#include "rl_test_support.hpp"

namespace hernav {
namespace {

// An episode that walks the grid's cells first .. first + cells - 1 and succeeds.
task::EpisodeRecord walk(int scene, int first, int cells) {
  task::EpisodeRecord o;
  o.episode.scene = scene;
  for (int c = first; c < first + cells; ++c) o.poses.push_back(sim::NavGrid::pose_index(c, 0));
  o.episode.goal_cell = first + cells - 1;
  o.steps = cells - 1;
  o.success = true;
  return o;
}

bool is_blue(const cv::Mat& image, cv::Point2f at, cv::Point offset) {
  const cv::Vec3b p = image.at<cv::Vec3b>(int(std::lround(at.y)) + offset.y, int(std::lround(at.x)) + offset.x);
  return p[0] > 150 && p[2] < 80;  // BGR
}

bool column_is_white(const cv::Mat& image, int column) {
  for (int r = 0; r < image.rows; ++r)
    if (image.at<cv::Vec3b>(r, column) != cv::Vec3b(255, 255, 255)) return false;
  return true;
}

TEST(Figures, TrajectoriesDrawEveryVisitedSceneSideBySide) {
  test::TinyAgentSetup s("figures");
  s.sim.scenes.push_back(s.sim.scenes.front());  // two scenes (the same room twice)
  const sim::Env env(s.sim);
  ASSERT_EQ(env.worlds().size(), 2u);
  const sim::TopDownMap map = sim::draw_top_down_map(*env.worlds()[0], s.sim.agent_height, 60.0);
  const auto pixel = [&](int cell) { return map.projection.to_pixel(env.worlds()[0]->grid->position(cell)); };
  task::EvalMetrics metrics;
  metrics.action_counts = {1, 1, 1};
  const auto read = [&](const std::vector<task::EpisodeRecord>& outcomes) {
    rl::plot_evaluation(outcomes, metrics, env.worlds(), s.sim.agent_height, s.run_dir);
    return cv::imread((s.run_dir / "trajectories.png").string(), cv::IMREAD_COLOR);
  };

  const cv::Mat one = read({walk(0, 0, 4), walk(0, 2, 6)});
  ASSERT_FALSE(one.empty());
  EXPECT_GE(one.cols, map.image.cols);       // widened where the legend is wider than the map
  EXPECT_EQ(one.rows, map.image.rows + 40);  // the legend below the map
  EXPECT_TRUE(is_blue(one, pixel(0), {0, 0}));  // the start dot where the first pose projects
  EXPECT_TRUE(column_is_white(one, one.cols - 1));  // nothing runs off the right edge

  // Scene 0's episode starts at cell 0, scene 1's at cell 8: each tile shows its own.
  const cv::Mat two = read({walk(0, 0, 4), walk(1, 8, 6)});
  ASSERT_FALSE(two.empty());
  EXPECT_EQ(two.cols, std::max(2 * map.image.cols + 8, one.cols));  // two maps and the gap between them
  EXPECT_EQ(two.rows, map.image.rows + 22 + 40);                    // each titled with its scene
  const cv::Point first_tile{0, 22}, second_tile{map.image.cols + 8, 22};
  EXPECT_TRUE(is_blue(two, pixel(0), first_tile));
  EXPECT_TRUE(is_blue(two, pixel(8), second_tile));
  EXPECT_FALSE(is_blue(two, pixel(8), first_tile));
  EXPECT_FALSE(is_blue(two, pixel(0), second_tile));
}

}  // namespace
}  // namespace hernav
