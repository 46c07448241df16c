// trajectories.png: one map when the evaluation stayed in one scene, the maps of several scenes
// side by side when it visited several, each with its own episodes drawn.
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

// An episode that walks the first `cells` cells of the scene's grid and succeeds.
rl::EpisodeOutcome walk(int scene, int cells) {
  rl::EpisodeOutcome o;
  o.scene = scene;
  for (int c = 0; c < cells; ++c) o.poses.push_back(sim::NavGrid::pose_index(c, 0));
  o.goal_cell = cells - 1;
  o.steps = cells - 1;
  o.success = true;
  return o;
}

TEST(Figures, TrajectoriesDrawEveryVisitedSceneSideBySide) {
  test::TinyAgentSetup s("figures");
  s.sim.scenes.push_back(s.sim.scenes.front());  // two scenes (the same room twice)
  const sim::Env env(s.sim);
  ASSERT_EQ(env.worlds().size(), 2u);
  const sim::TopDownMap map = sim::draw_top_down_map(*env.worlds()[0], s.sim.agent_height, 60.0);
  rl::EvalMetrics metrics;
  metrics.action_counts = {1, 1, 1};
  const auto read = [&](const std::vector<rl::EpisodeOutcome>& outcomes) {
    rl::plot_evaluation(outcomes, metrics, env.worlds(), s.sim.agent_height, s.run_dir);
    return cv::imread((s.run_dir / "trajectories.png").string(), cv::IMREAD_COLOR);
  };

  const cv::Mat one = read({walk(0, 4), walk(0, 6)});
  ASSERT_FALSE(one.empty());
  EXPECT_EQ(one.cols, map.image.cols);
  EXPECT_EQ(one.rows, map.image.rows + 40);  // the legend below the map
  // The start dot is drawn where the first pose's cell projects.
  const cv::Point2f start = map.projection.to_pixel(env.worlds()[0]->grid->position(0));
  const cv::Vec3b dot = one.at<cv::Vec3b>(int(std::lround(start.y)), int(std::lround(start.x)));
  EXPECT_GT(dot[0], 150);  // blue in BGR
  EXPECT_LT(dot[2], 80);

  const cv::Mat two = read({walk(0, 4), walk(1, 6)});
  ASSERT_FALSE(two.empty());
  EXPECT_EQ(two.cols, 2 * map.image.cols + 8);  // two maps and the gap between them
  EXPECT_EQ(two.rows, map.image.rows + 22 + 40);  // each titled with its scene
}

}  // namespace
}  // namespace hernav
