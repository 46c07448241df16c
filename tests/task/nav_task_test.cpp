// The navigation task: draws, success within the distance, collisions under both rules,
// time-outs, the rewards of lived and relabelled steps, the episode's record and the agent's input.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hernav/core/error.hpp"
#include "hernav/task/nav_task.hpp"
#include "hernav/task/reward.hpp"
#include "../support/error_message.hpp"
#include "../sim/sim_test_support.hpp"

namespace hernav {
namespace {

using sim::Action;
using sim::NavGrid;

int act(Action a) { return static_cast<int>(a); }

TEST(NavTask, DrawsAGoalFartherThanTheSuccessDistance) {
  task::NavTask episodes(test::small_room_config(), task::TaskConfig{});
  Rng rng(3);
  for (int k = 0; k < 200; ++k) {
    episodes.reset(rng);
    const task::TaskState& s = episodes.state();
    EXPECT_GT(s.distance, 0.36 + 1e-6);
    EXPECT_NEAR(s.distance, (s.agent.position - s.goal).norm(), 1e-12);
    EXPECT_GE(s.previous_action, 0);
    EXPECT_LT(s.previous_action, episodes.action_count());
  }
}

TEST(NavTask, ReachingTwoCellsFromTheGoalSucceeds) {
  task::NavTask episodes(test::small_room_config(), task::TaskConfig{});
  const auto& grid = *episodes.sim().world(0).grid;
  const int start = grid.start_cell();  // (-0.72, -0.72)
  // Goal three cells along +z: one move ahead leaves 0.36 m, the success distance.
  const int goal = grid.cell_at(0, 3);
  ASSERT_GE(goal, 0);
  const task::EpisodeSpec e = episodes.episode(0, NavGrid::pose_index(start, 0), goal, 2);
  EXPECT_NEAR(e.euclidean_m, 0.54, 1e-9);
  EXPECT_NEAR(e.shortest_path_m, 0.18, 1e-9);
  EXPECT_NEAR(e.geodesic_m, 0.54, 1e-9);  // to the goal cell itself: three cells
  episodes.begin(e);
  EXPECT_NEAR(episodes.state().distance, 0.54, 1e-9);
  const auto r = episodes.step(act(Action::MoveAhead));
  EXPECT_NEAR(episodes.state().distance, 0.36, 1e-9);
  EXPECT_TRUE(r.reached);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(r.reward, 0.0);  // the shaped reward's success
  EXPECT_TRUE(episodes.over());
  EXPECT_TRUE(episodes.record().success);
  EXPECT_NE(test::error_message([&] { episodes.step(act(Action::MoveAhead)); }).find("the episode is over"), std::string::npos);
}

TEST(NavTask, WithAStopActionOnlyStoppingWithinTheDistanceSucceeds) {
  task::TaskConfig rules;
  rules.stop_action = true;
  task::NavTask episodes(test::small_room_config(), rules);
  const int stop = episodes.sim().action_count();
  EXPECT_EQ(episodes.action_count(), stop + 1);
  EXPECT_TRUE(episodes.rules().is_stop(stop));
  const auto& grid = *episodes.sim().world(0).grid;
  const int start = grid.start_cell();
  const int goal = grid.cell_at(0, 3);  // one move ahead leaves 0.36 m
  episodes.begin(episodes.episode(0, NavGrid::pose_index(start, 0), goal, 2));
  const auto entered = episodes.step(act(Action::MoveAhead));
  EXPECT_FALSE(entered.reached);
  EXPECT_FALSE(entered.terminated);
  EXPECT_DOUBLE_EQ(entered.reward, -0.1);  // closer: entering the distance is no success
  const int pose = episodes.state().agent.pose;
  const auto stopped = episodes.step(stop);
  EXPECT_EQ(episodes.state().agent.pose, pose);
  EXPECT_TRUE(stopped.reached);
  EXPECT_TRUE(stopped.terminated);
  EXPECT_EQ(stopped.reward, 0.0);
  EXPECT_TRUE(episodes.record().success);
  EXPECT_FALSE(episodes.record().stopped_away);

  // STOP away from the goal ends the episode as a failure that costs task.reward.wrong_stop.
  episodes.begin(episodes.episode(0, NavGrid::pose_index(start, 0), grid.cell_at(3, 3), 2));
  const auto away = episodes.step(stop);
  EXPECT_FALSE(away.reached);
  EXPECT_TRUE(away.terminated);
  EXPECT_FALSE(away.collided);
  EXPECT_EQ(away.reward, rules.reward.wrong_stop);
  EXPECT_FALSE(episodes.record().success);
  EXPECT_FALSE(episodes.record().timeout);
  EXPECT_TRUE(episodes.record().stopped_away);

  // Without the key there is no fourth action.
  task::NavTask oracle_stop(test::small_room_config(), task::TaskConfig{});
  EXPECT_EQ(oracle_stop.action_count(), stop);
  EXPECT_FALSE(oracle_stop.rules().is_stop(stop));
}

TEST(NavTask, CollisionEndsTheEpisodeUnderTheThesisRule) {
  task::NavTask episodes(test::small_room_config(), task::TaskConfig{});
  const auto& grid = *episodes.sim().world(0).grid;
  const int wall_cell = grid.cell_at(-1, 0);  // x = -0.90, next to the west wall
  ASSERT_GE(wall_cell, 0);
  episodes.begin(episodes.episode(0, NavGrid::pose_index(wall_cell, 1), grid.cell_at(3, 3)));
  const auto r = episodes.step(act(Action::MoveAhead));
  EXPECT_TRUE(r.collided);
  EXPECT_FALSE(r.moved);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.reward, -1.0);
  EXPECT_TRUE(episodes.record().collision);
  EXPECT_EQ(episodes.record().first_collision_step, 1);
}

TEST(NavTask, CollisionOnlyFailsTheMoveUnderAi2ThorRules) {
  task::TaskConfig rules;
  rules.collision_ends_episode = false;
  rules.reward.collision = -5.0;
  task::NavTask episodes(test::small_room_config(), rules);
  const auto& grid = *episodes.sim().world(0).grid;
  const int wall_cell = grid.cell_at(-1, 0);
  episodes.begin(episodes.episode(0, NavGrid::pose_index(wall_cell, 1), grid.cell_at(3, 3)));
  EXPECT_FALSE(episodes.step(act(Action::RotateLeft)).over());
  episodes.step(act(Action::RotateRight));
  const auto r = episodes.step(act(Action::MoveAhead));
  EXPECT_TRUE(r.collided);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.reward, -5.0);
  EXPECT_EQ(episodes.state().agent.cell, wall_cell);
  EXPECT_EQ(episodes.record().first_collision_step, 3);
  EXPECT_FALSE(episodes.step(act(Action::RotateLeft)).over());
}

TEST(NavTask, TimeOutIsNotATrueEnd) {
  task::TaskConfig rules;
  rules.max_steps = 5;
  task::NavTask episodes(test::small_room_config(), rules);
  const auto& grid = *episodes.sim().world(0).grid;
  episodes.begin(episodes.episode(0, NavGrid::pose_index(grid.start_cell(), 0), grid.cell_at(4, 4)));
  task::TaskStep r;
  for (int k = 0; k < 5; ++k) r = episodes.step(act(Action::RotateLeft));
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(episodes.state().steps, 5);
  EXPECT_TRUE(episodes.record().timeout);
  EXPECT_EQ(episodes.record().steps, 5);
}

TEST(NavTask, SameSeedGivesTheSameEpisodes) {
  task::NavTask a(test::small_room_config(), task::TaskConfig{}), b(test::small_room_config(), task::TaskConfig{});
  Rng ra(11), rb(11);
  for (int k = 0; k < 20; ++k) {
    a.reset(ra);
    b.reset(rb);
    EXPECT_EQ(a.state().agent.pose, b.state().agent.pose);
    EXPECT_EQ(a.state().goal_cell, b.state().goal_cell);
    EXPECT_EQ(a.state().previous_action, b.state().previous_action);
  }
}

TEST(NavTask, MisuseIsAClearError) {
  task::NavTask episodes(test::small_room_config(), task::TaskConfig{});
  EXPECT_NE(test::error_message([&] { episodes.step(0); }).find("call reset before the first step"), std::string::npos);
  Rng rng(2);
  episodes.reset(rng);
  EXPECT_NE(test::error_message([&] { episodes.step(3); }).find("action 3 is out of range"), std::string::npos);
  EXPECT_NE(test::error_message([&] { episodes.episode(0, 1 << 20, 0); }).find("is not on the grid"), std::string::npos);
  EXPECT_NE(test::error_message([&] { episodes.episode(4, 0, 0); }).find("no scene 4"), std::string::npos);
}

// The record is the sum of its steps, and the rules score a step of any goal (HER's relabelling)
// exactly as the episode scored it.
TEST(NavTask, TheRecordAddsUpItsStepsAndTheRulesScoreThemAgain) {
  task::TaskConfig rules;
  rules.collision_ends_episode = false;
  task::NavTask episodes(test::small_room_config(), rules);
  const double cell = episodes.sim().world(0).grid->grid_size();
  Rng rng(7);
  int collisions_seen = 0;
  for (int k = 0; k < 30; ++k) {
    episodes.reset(rng);
    double sum = 0;
    int moves = 0, first_collision = 0;
    while (!episodes.over()) {
      const task::TaskState before = episodes.state();
      const auto r = episodes.step(static_cast<int>(rng.below(3)));
      const task::TaskState& after = episodes.state();
      sum += r.reward;
      moves += after.agent.cell != before.agent.cell;
      if (r.collided && first_collision == 0) first_collision = after.steps;
      EXPECT_EQ(r.reward, episodes.rules().reward(0, before.agent.position, after.agent.position, before.goal, r.collided));
      EXPECT_EQ(r.reward, task::reward(rules.reward, before.distance, after.distance, r.collided, rules.success_distance));
      EXPECT_EQ(after.previous_position, before.agent.position);
    }
    const task::EpisodeRecord& record = episodes.record();
    EXPECT_DOUBLE_EQ(record.episode_return, sum);
    EXPECT_EQ(record.poses.size(), record.actions.size() + 1);
    EXPECT_EQ(int(record.actions.size()), record.steps);
    EXPECT_NEAR(record.path_m, moves * cell, 1e-9);
    EXPECT_EQ(record.first_collision_step, first_collision);
    EXPECT_EQ(record.collision, first_collision > 0);
    EXPECT_NE(record.success, record.timeout);
    collisions_seen += record.collision;
  }
  EXPECT_GT(collisions_seen, 0) << "random walks in a small room bump into walls";
}

TEST(NavTask, ObserveWritesTheCodeThePositionTheGoalAndThePreviousAction) {
  task::NavTask episodes(test::small_room_config(), task::TaskConfig{});
  const int poses = episodes.sim().world(0).grid->pose_count();
  task::LatentTable latents(3);
  latents.add_scene(poses);
  for (int p = 0; p < poses; ++p)
    for (int d = 0; d < 3; ++d) latents.code(0, p)[d] = float(p) + 0.25f * float(d);
  const task::ObservationLayout layout{3, true, 3};
  Rng rng(9);
  episodes.reset(rng);
  episodes.step(act(Action::RotateRight));
  std::vector<float> x(static_cast<std::size_t>(layout.size()), -1.0f);
  episodes.observe(layout, latents, x.data());
  const task::TaskState& s = episodes.state();
  EXPECT_EQ(x[0], float(s.agent.pose));
  EXPECT_EQ(x[2], float(s.agent.pose) + 0.5f);
  EXPECT_EQ(x[3], float(s.agent.position.x()));
  EXPECT_EQ(x[4], float(s.agent.position.y()));
  EXPECT_EQ(x[5], float(s.goal.x()));
  EXPECT_EQ(x[6], float(s.goal.y()));
  EXPECT_EQ(std::vector<float>(x.begin() + 7, x.end()), (std::vector<float>{0, 0, 1}));  // RotateRight
}

TEST(NavTask, TheGoalInTheAgentsFrameIsItsDistanceBearingAndTheHeading) {
  // The agent at the origin, the goal 1 m along +x. Heading 0 looks along +z, so the goal lies
  // a quarter turn to the left (bearing -90°); heading 3 looks along +x, straight at it; heading
  // 1 along -x, behind it; heading 2 along -z, to the right.
  const task::ObservationLayout layout{1, false, 3, task::GoalFrame::agent};
  ASSERT_EQ(layout.size(), 1 + 5 + 3);
  const float code = 7.0f;
  struct Case {
    int heading;
    float sine, cosine;
  };
  for (const Case c : {Case{0, -1, 0}, Case{3, 0, 1}, Case{1, 0, -1}, Case{2, 1, 0}}) {
    std::vector<float> x(static_cast<std::size_t>(layout.size()), -9.0f);
    task::write_observation(layout, &code, {0, 0}, c.heading, {1, 0}, 1, x.data());
    EXPECT_EQ(x[0], 7.0f);
    EXPECT_NEAR(x[1], 1.0f, 1e-6) << "distance, heading " << c.heading;
    EXPECT_NEAR(x[2], c.sine, 1e-6) << "heading " << c.heading;
    EXPECT_NEAR(x[3], c.cosine, 1e-6) << "heading " << c.heading;
    const float yaw = float(c.heading) * 1.5707964f;
    EXPECT_NEAR(x[4], std::sin(yaw), 1e-6);
    EXPECT_NEAR(x[5], std::cos(yaw), 1e-6);
    EXPECT_EQ(std::vector<float>(x.begin() + 6, x.end()), (std::vector<float>{0, 1, 0}));
  }
  // And agreeing with the grid: a MoveAhead from a pose whose goal is straight ahead brings it nearer.
  task::NavTask episodes(test::small_room_config(), task::TaskConfig{});
  const auto& grid = *episodes.sim().world(0).grid;
  const int start = grid.start_cell(), goal = grid.cell_at(0, 3);
  for (int heading = 0; heading < 4; ++heading) {
    episodes.begin(episodes.episode(0, NavGrid::pose_index(start, heading), goal));
    task::LatentTable latents(1);
    latents.add_scene(grid.pose_count());
    std::vector<float> x(static_cast<std::size_t>(layout.size()));
    episodes.observe(layout, latents, x.data());
    EXPECT_NEAR(x[3], heading == 0 ? 1.0f : heading == 2 ? -1.0f : 0.0f, 1e-6) << heading;  // the goal is along +z
  }
}

TEST(VisitMemory, CountsReturnsHereAndEntriesAroundInTheAgentsFrame) {
  // Cell A at the origin, B one cell along +z: the agent went A -> B, turned in B, came back to A
  // and turned in A. A was entered twice (one return), B once; turning on the spot enters nothing.
  const float cell = 0.2f;
  const Eigen::Vector2f a{0, 0}, b{0, 0.2f};
  const std::vector<Eigen::Vector2f> path{a, b, b + Eigen::Vector2f{0.01f, 0}, a, a};
  const float third = 1.0f / 3.0f;
  // [here, ahead, right, behind, left]: heading 0 looks along +z (B ahead), 1 along -x (B to its
  // left), 2 along -z (B behind), 3 along +x (B to its right).
  const std::vector<std::vector<float>> expected{
      {third, third, 0, 0, 0}, {third, 0, 0, 0, third}, {third, 0, 0, third, 0}, {third, 0, third, 0, 0}};
  for (int heading = 0; heading < 4; ++heading) {
    std::vector<float> v(task::kVisitInputs, -1.0f);
    task::write_visits(path.data(), static_cast<int>(path.size()), heading, cell, v.data());
    for (int k = 0; k < task::kVisitInputs; ++k) EXPECT_NEAR(v[k], expected[heading][k], 1e-6) << heading << ", " << k;
  }
  // The first step remembers nothing.
  std::vector<float> first(task::kVisitInputs, -1.0f);
  task::write_visits(path.data(), 1, 0, cell, first.data());
  EXPECT_EQ(first, std::vector<float>(task::kVisitInputs, 0.0f));
  // Counts stop at the cap: A entered five times, B four.
  const std::vector<Eigen::Vector2f> bounce{a, b, a, b, a, b, a, b, a};
  std::vector<float> v(task::kVisitInputs);
  task::write_visits(bounce.data(), static_cast<int>(bounce.size()), 0, cell, v.data());
  EXPECT_EQ(v, (std::vector<float>{1, 1, 0, 0, 0}));
  EXPECT_NE(test::error_message([&] { task::write_visits(path.data(), 0, 0, cell, v.data()); }), "");
}

TEST(VisitMemory, ComesAfterTheDepthStripAndIsNeededWhenTheLayoutHasIt) {
  task::ObservationLayout layout{1, true, 3, task::GoalFrame::world, true, 1, task::kVisitInputs, 0.18f};
  ASSERT_EQ(layout.size(), 1 + 1 + 5 + 2 + 2 + 3);
  const float code[2] = {7, 8};
  const float visits[task::kVisitInputs] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f};
  std::vector<float> x(static_cast<std::size_t>(layout.size()), -1.0f);
  task::write_observation(layout, code, {1, 2}, 0, {3, 4}, 2, x.data(), visits);
  EXPECT_EQ(x, (std::vector<float>{7, 8, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 1, 2, 3, 4, 0, 0, 1}));
  EXPECT_NE(test::error_message([&] { task::write_observation(layout, code, {1, 2}, 0, {3, 4}, 2, x.data()); })
                .find("rl.visit_memory"),
            std::string::npos);
  // NavTask's own walk: MoveAhead then MoveBack returns to the start, which it now remembers.
  task::NavTask episodes(test::small_room_config(), task::TaskConfig{});
  const auto& grid = *episodes.sim().world(0).grid;
  const int start = grid.start_cell();
  ASSERT_GE(grid.neighbour(start, 0), 0) << "the small room has floor along +z of its start";
  int far = start;  // a goal the walk does not reach
  for (int c = 0; c < grid.cell_count(); ++c)
    if ((grid.position(c) - grid.position(start)).norm() > (grid.position(far) - grid.position(start)).norm()) far = c;
  episodes.begin(episodes.episode(0, NavGrid::pose_index(start, 0), far));
  task::LatentTable latents(1);
  latents.add_scene(grid.pose_count());
  layout.depth = 0;
  std::vector<float> y(static_cast<std::size_t>(layout.size()));
  episodes.step(act(Action::MoveAhead));
  episodes.observe(layout, latents, y.data());
  EXPECT_EQ(std::vector<float>(y.begin() + 1, y.begin() + 6), (std::vector<float>{0, 0, 0, 1.0f / 3.0f, 0}));  // start behind
  episodes.step(act(Action::RotateLeft));
  episodes.step(act(Action::RotateLeft));
  episodes.step(act(Action::MoveAhead));
  episodes.observe(layout, latents, y.data());
  EXPECT_EQ(std::vector<float>(y.begin() + 1, y.begin() + 6), (std::vector<float>{1.0f / 3.0f, 0, 0, 1.0f / 3.0f, 0}));
}

}  // namespace
}  // namespace hernav
