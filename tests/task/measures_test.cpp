// The measures of a set of episodes, worked out by hand: rates and their intervals, SPL on the
// episodes' shortest paths, steps of successful episodes, the success/failure ratio and F1.
#include <gtest/gtest.h>

#include <cmath>

#include "hernav/task/measures.hpp"

namespace hernav::task {
namespace {

EpisodeRecord ended(bool success, bool collision, bool timeout, int steps, double path_m, double shortest_m,
                    std::vector<int> actions = {}) {
  EpisodeRecord r;
  r.success = success;
  r.collision = collision;
  r.timeout = timeout;
  r.steps = steps;
  r.path_m = path_m;
  r.episode.shortest_path_m = shortest_m;
  r.actions = std::move(actions);
  return r;
}

TEST(Measures, RatesSplAndStepsOfFourEpisodes) {
  const std::vector<EpisodeRecord> records = {
      ended(true, false, false, 4, 0.54, 0.54, {0, 0, 1}),   // the shortest way: SPL 1
      ended(true, true, false, 10, 1.08, 0.36, {0, 2}),      // three times as far (and bumped, not fatal): 1/3
      ended(false, true, false, 2, 0.18, 0.72, {0}),         // a collision: 0
      ended(false, false, true, 200, 3.6, 1.8, {2, 2, 2})};  // a time-out: 0
  const EvalMetrics m = summarize(records, 3);
  EXPECT_EQ(m.episodes, 4);
  EXPECT_DOUBLE_EQ(m.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(m.collision_rate, 0.25);  // a success that bumped counts as a success
  EXPECT_DOUBLE_EQ(m.timeout_rate, 0.25);
  EXPECT_NEAR(m.spl, (1.0 + 1.0 / 3.0) / 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.mean_steps_success, 7.0);
  EXPECT_DOUBLE_EQ(m.median_steps_success, 7.0);
  ASSERT_TRUE(m.success_failure_ratio.has_value());
  EXPECT_DOUBLE_EQ(*m.success_failure_ratio, 1.0);
  const double precision = 2.0 / 3.0, recall = 0.5;
  EXPECT_NEAR(m.f1, 2 * precision * recall / (precision + recall), 1e-12);
  EXPECT_EQ(m.action_counts, (std::vector<int>{4, 1, 4}));
  const Interval w = wilson_interval(2, 4);
  EXPECT_DOUBLE_EQ(m.success_ci95.low, w.low);
  EXPECT_DOUBLE_EQ(m.success_ci95.high, w.high);
}

TEST(Measures, AStartWithinReachAndAnUnknownShortestPath) {
  // A shortest path of 0 (the start already counts) scores 1; an unknown one (NaN) scores 0.
  const EvalMetrics m = summarize({ended(true, false, false, 1, 0.18, 0.0), ended(true, false, false, 3, 0.5, NAN)}, 3);
  EXPECT_DOUBLE_EQ(m.spl, 0.5);
  EXPECT_FALSE(m.success_failure_ratio.has_value());  // nothing failed
  EXPECT_TRUE(std::isnan(summarize({ended(false, true, false, 1, 0, 0.36)}, 3).mean_steps_success));
}

TEST(Measures, TheJsonNamesEveryMetricAndItsInterval) {
  const std::string json = metrics_json(summarize({ended(true, false, false, 4, 0.54, 0.54)}, 3));
  for (const char* key : {"\"episodes\"", "\"success_rate\"", "\"spl\"", "\"f1\"", "\"success_rate_ci95\"",
                          "\"collision_rate_ci95\"", "\"timeout_rate_ci95\"", "\"action_counts\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}


TEST(Measures, SplToTheGoalPointIsHabitatsAndReadsHigherUnderTheOracleStop) {
  // A straight walk of 0.54 m that stops on entering the radius of a goal 0.9 m away: the
  // shortest way to the radius is 0.54 m (SPL 1), to the point 0.9 m (Habitat's SPL caps at 1).
  // A detour of 1.08 m: 0.54 / 1.08 and 0.9 / 1.08.
  std::vector<EpisodeRecord> records = {ended(true, false, false, 3, 0.54, 0.54), ended(true, false, false, 6, 1.08, 0.54)};
  for (auto& r : records) r.episode.geodesic_m = 0.9;
  const EvalMetrics m = summarize(records, 3);
  EXPECT_NEAR(m.spl, (1.0 + 0.5) / 2, 1e-12);
  EXPECT_NEAR(m.spl_goal_point, (1.0 + 0.9 / 1.08) / 2, 1e-12);
}

TEST(Measures, TheThesisRuleCutsAPlayedEpisodeAtItsFirstCollision) {
  // Played with collisions not fatal: a move (cell 0 -> 1), a blocked move at step 2, a turn, a
  // move (1 -> 2) and success at step 4.
  EpisodeRecord played;
  played.poses = {0 * 4 + 0, 1 * 4 + 0, 1 * 4 + 0, 1 * 4 + 1, 2 * 4 + 1};
  played.actions = {0, 0, 2, 0};
  played.success = true;
  played.collision = true;
  played.first_collision_step = 2;
  played.steps = 4;
  played.path_m = 0.36;
  const EpisodeRecord cut = under_thesis_rule(played, 0.18);
  EXPECT_FALSE(cut.success);
  EXPECT_TRUE(cut.collision);
  EXPECT_FALSE(cut.timeout);
  EXPECT_EQ(cut.steps, 2);
  EXPECT_EQ(cut.actions, (std::vector<int>{0, 0}));
  EXPECT_EQ(cut.poses, (std::vector<int>{0, 4, 4}));
  EXPECT_DOUBLE_EQ(cut.path_m, 0.18);
  // Without a collision nothing changes.
  played.first_collision_step = 0;
  played.collision = false;
  const EpisodeRecord same = under_thesis_rule(played, 0.18);
  EXPECT_TRUE(same.success);
  EXPECT_EQ(same.steps, 4);
  EXPECT_DOUBLE_EQ(same.path_m, 0.36);
}

}  // namespace
}  // namespace hernav::task
