// The exploration schedule of thesis eq. 4.1: epsilon decays by (1 - 1/n) per episode or per step
// down to its floor.
#include <gtest/gtest.h>

#include <cmath>

#include "hernav/core/error.hpp"
#include "hernav/rl/epsilon.hpp"

namespace hernav::rl {
namespace {

TEST(Epsilon, FollowsEquation41AndStopsAtTheFloor) {
  EpsilonConfig config;
  config.n = 10;
  config.decay_per = EpsilonDecay::episode;
  EpsilonSchedule schedule(config);
  EXPECT_EQ(schedule.value(), 1.0);
  schedule.after_step();  // decays per episode, not per step
  EXPECT_EQ(schedule.value(), 1.0);
  schedule.after_episode();
  EXPECT_DOUBLE_EQ(schedule.value(), 0.9);
  schedule.after_episode();
  EXPECT_DOUBLE_EQ(schedule.value(), 0.81);
  for (int k = 0; k < 1000; ++k) schedule.after_episode();
  EXPECT_EQ(schedule.value(), 0.01);

  config.decay_per = EpsilonDecay::step;
  EpsilonSchedule per_step(config);
  per_step.after_episode();
  EXPECT_EQ(per_step.value(), 1.0);
  for (int k = 0; k < 5; ++k) per_step.after_step();
  EXPECT_NEAR(per_step.value(), std::pow(0.9, 5), 1e-12);
}

TEST(Epsilon, FloorAtReachesTheFloorAtThatShareOfTheRunWhateverItsLength) {
  EpsilonConfig config;
  config.floor_at = 0.5;
  for (const int episodes : {600, 24000}) {
    EpsilonSchedule schedule(epsilon_for_run(config, episodes));
    int reached = -1;
    for (int e = 1; e <= episodes && reached < 0; ++e) {
      schedule.after_episode();
      if (schedule.value() <= config.floor * (1 + 1e-9)) reached = e;
    }
    EXPECT_NEAR(reached, episodes / 2, 1) << episodes << " episodes";
  }
  // Off, it is the config's n; per step it is refused.
  config.floor_at = 0;
  config.n = 150;
  EXPECT_EQ(epsilon_for_run(config, 24000).n, 150);
  config.floor_at = 0.3;
  config.decay_per = EpsilonDecay::step;
  EXPECT_THROW(epsilon_for_run(config, 24000), Error);
}

}  // namespace
}  // namespace hernav::rl
