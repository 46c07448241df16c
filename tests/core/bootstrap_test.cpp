// The two-level bootstrap on synthetic studies whose true success rate is known: rooms differ
// (Beta-distributed rates) and seeds differ (an agent-wide offset), as in a generalisation study.
#include <gtest/gtest.h>

#include <random>

#include "hernav/core/bootstrap.hpp"
#include "hernav/core/error.hpp"

namespace hernav {
namespace {

// Rate of seed s in room r: 0.9 p_r + 0.1 q_s with p_r ~ Beta(4, 1) (mean 0.8) and q_s ~ U(0, 1)
// (mean 0.5): the population's rate is 0.77, the rooms' spread dominates and the seeds' adds.
constexpr double kTrueRate = 0.9 * 0.8 + 0.1 * 0.5;

struct Study {
  ClusteredOutcomes outcomes;
  std::vector<double> room_rate, seed_offset;
};

double beta(std::mt19937_64& g, double a, double b) {
  const double x = std::gamma_distribution<double>(a, 1.0)(g), y = std::gamma_distribution<double>(b, 1.0)(g);
  return x / (x + y);
}

Study synthetic_study(std::uint64_t seed, int seeds, int rooms, int episodes_per_room) {
  std::mt19937_64 g(seed);
  Study s{ClusteredOutcomes(seeds, rooms), {}, {}};
  for (int r = 0; r < rooms; ++r) s.room_rate.push_back(beta(g, 4, 1));
  for (int k = 0; k < seeds; ++k) s.seed_offset.push_back(std::uniform_real_distribution<double>(0, 1)(g));
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < seeds; ++k)
    for (int r = 0; r < rooms; ++r)
      for (int e = 0; e < episodes_per_room; ++e)
        s.outcomes.add(k, r, u(g) < 0.9 * s.room_rate[r] + 0.1 * s.seed_offset[k] ? 1.0 : 0.0);
  return s;
}

TEST(TwoLevelBootstrap, CoversTheTrueRateWhereTheWilsonIntervalDoesNot) {
  // 200 studies of 5 seeds x 40 rooms x 5 episodes. The bootstrap's 95 % interval holds the true
  // rate in about 95 % of them; Wilson's, which takes the 1,000 episodes as independent, in far
  // fewer: rooms and seeds make the episodes of one study alike.
  int bootstrap_covers = 0, wilson_covers = 0;
  const int studies = 200;
  for (int i = 0; i < studies; ++i) {
    const Study s = synthetic_study(1000 + i, 5, 40, 5);
    const BootstrapEstimate b = two_level_bootstrap(s.outcomes, 500, i);
    const Interval w = wilson_interval(s.outcomes.mean() * s.outcomes.episodes(), s.outcomes.episodes());
    bootstrap_covers += b.ci.low <= kTrueRate && kTrueRate <= b.ci.high;
    wilson_covers += w.low <= kTrueRate && kTrueRate <= w.high;
    EXPECT_DOUBLE_EQ(b.estimate, s.outcomes.mean());
    EXPECT_LE(b.ci.low, b.estimate);
    EXPECT_GE(b.ci.high, b.estimate);
  }
  const double bootstrap = double(bootstrap_covers) / studies, wilson = double(wilson_covers) / studies;
  // Measured: 96 % and 60 %. 200 studies put a standard error of 1.5 points on each.
  EXPECT_GE(bootstrap, 0.90) << "wilson " << wilson;
  EXPECT_LE(bootstrap, 0.99) << "wilson " << wilson;
  EXPECT_LE(wilson, bootstrap - 0.2) << "bootstrap " << bootstrap;
}

TEST(TwoLevelBootstrap, OneSeedIsTheRoomBootstrap) {
  // Every room of one seed succeeds always or never: the episodes within a room add nothing, so
  // the interval is that of 30 rooms' 0/1 outcomes, wider than 300 episodes would give.
  ClusteredOutcomes o(1, 30);
  for (int r = 0; r < 30; ++r)
    for (int e = 0; e < 10; ++e) o.add(0, r, r < 24 ? 1.0 : 0.0);
  const BootstrapEstimate b = two_level_bootstrap(o, 4000, 7);
  EXPECT_DOUBLE_EQ(b.estimate, 0.8);
  const Interval rooms = wilson_interval(24, 30), episodes = wilson_interval(240, 300);
  EXPECT_GT(b.ci.high - b.ci.low, 1.5 * (episodes.high - episodes.low));
  EXPECT_NEAR(b.ci.high - b.ci.low, rooms.high - rooms.low, 0.08);
}

TEST(TwoLevelBootstrap, APairedDifferenceSeesWhatTwoSeparateIntervalsMiss) {
  // Arm b succeeds wherever a does, and on 6 % more episodes. Rooms vary so much that the two
  // arms' own intervals overlap, but their paired difference is clearly above zero.
  const Study s = synthetic_study(77, 3, 60, 5);
  ClusteredOutcomes a(3, 60), b(3, 60);
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(0, 1);
  int extra = 0, total = 0;
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 60; ++r) {
      const double mean = s.outcomes.sum(k, r) / s.outcomes.count(k, r);
      for (int e = 0; e < s.outcomes.count(k, r); ++e) {
        const bool success = e < std::lround(mean * s.outcomes.count(k, r));
        const bool more = !success && u(g) < 0.3;
        a.add(k, r, success);
        b.add(k, r, success || more);
        extra += more;
        ++total;
      }
    }
  const BootstrapEstimate ia = two_level_bootstrap(a, 2000, 1), ib = two_level_bootstrap(b, 2000, 1);
  const BootstrapEstimate d = two_level_bootstrap(ClusteredOutcomes::difference(b, a), 2000, 1);
  EXPECT_DOUBLE_EQ(d.estimate, double(extra) / total);
  EXPECT_GT(ia.ci.high, ib.ci.low) << "the arms' intervals overlap";
  EXPECT_GT(d.ci.low, 0.0);
  EXPECT_LT(d.ci.low, d.estimate);
}

TEST(TwoLevelBootstrap, SameSeedSameInterval) {
  const Study s = synthetic_study(3, 3, 20, 5);
  const BootstrapEstimate x = two_level_bootstrap(s.outcomes, 300, 9), y = two_level_bootstrap(s.outcomes, 300, 9);
  EXPECT_EQ(x.ci.low, y.ci.low);
  EXPECT_EQ(x.ci.high, y.ci.high);
}

TEST(TwoLevelBootstrap, RefusesArmsOfOtherEpisodesAndBadArguments) {
  ClusteredOutcomes a(2, 3), b(2, 3), c(2, 4);
  a.add(0, 0, 1);
  EXPECT_THROW(ClusteredOutcomes::difference(a, b), Error);  // 1 episode against none
  EXPECT_THROW(ClusteredOutcomes::difference(a, c), Error);
  EXPECT_THROW(a.add(2, 0, 1), Error);
  EXPECT_THROW(ClusteredOutcomes(0, 3), Error);
  EXPECT_THROW(two_level_bootstrap(a, 5), Error);
  EXPECT_THROW(two_level_bootstrap(a, 100, 1, 1.5), Error);
  EXPECT_TRUE(std::isnan(two_level_bootstrap(b, 100).estimate));
}

}  // namespace
}  // namespace hernav
