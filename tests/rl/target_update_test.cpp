// The target network: a hard copy every C updates (the thesis's rule) or Polyak blending.
#include <gtest/gtest.h>

#include <algorithm>

#include "hernav/rl/drqn_network.hpp"

namespace hernav::rl {
namespace {

bool same(std::span<const float> a, std::span<const float> b) { return std::equal(a.begin(), a.end(), b.begin()); }

TEST(TargetUpdate, HardCopyEveryCUpdates) {
  NetworkConfig n;
  n.latent = 6, n.lstm_units = 8, n.fc_units = 8;
  UpdateConfig u;
  u.target_update = TargetUpdate::copy;
  u.copy_every = 3;
  DoubleQLearner learner(n, u, 1);
  const auto batch = random_sequence_batch(n, 4, 5, 4);
  learner.update(batch);
  learner.update(batch);
  EXPECT_FALSE(same(learner.target().params().values(), learner.online().params().values()));
  learner.update(batch);
  EXPECT_TRUE(same(learner.target().params().values(), learner.online().params().values()));
  EXPECT_EQ(learner.updates(), 3);
  learner.update(batch);
  EXPECT_FALSE(same(learner.target().params().values(), learner.online().params().values()));
}

TEST(TargetUpdate, PolyakBlendsEveryUpdate) {
  NetworkConfig n;
  n.latent = 6, n.lstm_units = 8, n.fc_units = 8;
  UpdateConfig u;
  u.polyak = 1.0;  // a blend of 1 is a copy after every update
  DoubleQLearner learner(n, u, 1);
  learner.update(random_sequence_batch(n, 4, 5, 4));
  EXPECT_TRUE(same(learner.target().params().values(), learner.online().params().values()));
}

}  // namespace
}  // namespace hernav::rl
