#include <gtest/gtest.h>

#include "hernav/rl/drqn_network.hpp"

namespace hernav::rl {
namespace {

// Two transitions, three actions, gamma 0.5, worked by hand.
//   i=0: Q_online(o') = (1, 5, 2) -> a* = 1; Q_target(o') = (9, 3, 4); r = 1, not done
//        double:     y = 1 + 0.5 * 3 = 2.5      target_max: y = 1 + 0.5 * 9 = 5.5
//   i=1: Q_online(o') = (0, -1, 7) -> a* = 2; Q_target(o') = (2, 8, -6); r = -1, done
//        both:       y = -1 (no bootstrap through a true terminal)
TEST(QTargets, DoubleQAndTargetMaxOnAHandMadeBatch) {
  const std::vector<float> online{1, 5, 2, 0, -1, 7}, target{9, 3, 4, 2, 8, -6};
  const std::vector<float> rewards{1, -1}, dones{0, 1}, mask{1, 1};
  std::vector<float> y(2);
  q_targets(online, target, 3, rewards, dones, mask, 2, 0.5, TargetRule::double_q, 1, y);
  EXPECT_FLOAT_EQ(y[0], 2.5f);
  EXPECT_FLOAT_EQ(y[1], -1.0f);
  q_targets(online, target, 3, rewards, dones, mask, 2, 0.5, TargetRule::target_max, 1, y);
  EXPECT_FLOAT_EQ(y[0], 5.5f);
  EXPECT_FLOAT_EQ(y[1], -1.0f);
}

// n-step targets on two hand-made sequences of four steps (time-major, two columns), gamma 0.5,
// one action so the bootstrap is the target's Q at o_{t+1}, written B_t.
//   column 0: r = 1, 2, 3, 4; B = 10, 20, 30, 40; no ends.
//     n = 2: y_0 = 1 + 0.5 * 2 + 0.25 * 20 = 7, y_1 = 2 + 1.5 + 7.5 = 11, y_2 = 3 + 2 + 10 = 15,
//            y_3 = 4 + 0.5 * 40 = 24 (the sequence's last step: one step only).
//   column 1: r = 1, 1, 1, 0; B = 8, 8, 8, 8; step 1 is a true end (done), steps 2-3 padding.
//     n = 3: y_0 = 1 + 0.5 * 1 = 1.5 (stops at the end, no bootstrap), y_1 = 1.
//   The same column with the end a time-out (not done, step 2 padding): y_0 = 1 + 0.5 + 0.25 * 8 = 3.5.
TEST(QTargets, NStepSumsRewardsUntilTheSequenceOrTheEpisodeEnds) {
  const std::vector<float> q{10, 8, 20, 8, 30, 8, 40, 8};  // online and target alike
  const std::vector<float> rewards{1, 1, 2, 1, 3, 1, 4, 0};
  std::vector<float> dones{0, 0, 0, 1, 0, 0, 0, 0}, mask{1, 1, 1, 1, 1, 0, 1, 0};
  std::vector<float> y(8);
  q_targets(q, q, 1, rewards, dones, mask, 2, 0.5, TargetRule::double_q, 2, y);
  EXPECT_FLOAT_EQ(y[0], 7.0f);
  EXPECT_FLOAT_EQ(y[2], 11.0f);
  EXPECT_FLOAT_EQ(y[4], 15.0f);
  EXPECT_FLOAT_EQ(y[6], 24.0f);
  q_targets(q, q, 1, rewards, dones, mask, 2, 0.5, TargetRule::double_q, 3, y);
  EXPECT_FLOAT_EQ(y[1], 1.5f);
  EXPECT_FLOAT_EQ(y[3], 1.0f);
  dones[3] = 0;
  q_targets(q, q, 1, rewards, dones, mask, 2, 0.5, TargetRule::double_q, 3, y);
  EXPECT_FLOAT_EQ(y[1], 3.5f);
  EXPECT_THROW(q_targets(q, q, 1, rewards, dones, mask, 3, 0.5, TargetRule::double_q, 3, y), Error);
}

NetworkConfig small_network() {
  NetworkConfig c;
  c.latent = 6, c.position = 2, c.goal = 2, c.actions = 3, c.lstm_units = 8, c.fc_units = 16;
  return c;
}

SequenceBatch random_batch(const NetworkConfig& net, int tau, int batch, Rng& rng) {
  SequenceBatch b;
  b.inputs.resize({tau + 1, batch, net.input_size()});
  for (std::size_t i = 0; i < b.inputs.size(); ++i) b.inputs[i] = static_cast<float>(rng.normal());
  for (int i = 0; i < tau * batch; ++i) {
    b.actions.push_back(static_cast<int>(rng.below(3)));
    b.rewards.push_back(static_cast<float>(rng.normal()));
    b.dones.push_back(rng.chance(0.2) ? 1.0f : 0.0f);
    b.mask.push_back(i >= (tau - 2) * batch && i % batch == 0 ? 0.0f : 1.0f);  // one padded sequence end
  }
  return b;
}

// The update's loss is the masked MSE between Q(o_t, a_t) and the double-Q target computed from
// the same tau + 1 step pass: recompute it from separate forward passes and compare.
TEST(DoubleQLearner, LossMatchesTargetsFromSeparatePasses) {
  const NetworkConfig net = small_network();
  for (const int n_step : {1, 3}) {
    UpdateConfig cfg;
    cfg.gamma = 0.9;
    cfg.n_step = n_step;
    DoubleQLearner learner(net, cfg, 3);
    Rng rng(4);
    const int tau = 5, batch = 4, na = 3;
    SequenceBatch b = random_batch(net, tau, batch, rng);
    // Make the target differ from the online network so the two roles matter.
    for (float& v : learner.target().params().values()) v += 0.05f * static_cast<float>(rng.normal());

    const nn::Tensor<float> q = learner.online().forward(b.inputs);
    const nn::Tensor<float> qt = learner.target().forward(b.inputs);
    // The double-Q bootstrap at o_{t+1} of step t in column i.
    const auto bootstrap = [&](int t, int i) {
      const std::size_t next = static_cast<std::size_t>((t + 1) * batch + i);
      int best = 0;
      for (int a = 1; a < na; ++a)
        if (q[next * na + a] > q[next * na + best]) best = a;
      return static_cast<double>(qt[next * na + best]);
    };
    double loss = 0, weight = 0;
    for (int t = 0; t < tau; ++t)
      for (int i = 0; i < batch; ++i) {
        // Rewards of up to n steps, stopping at a true end or before padding, then the bootstrap.
        double y = 0, discount = 1;
        for (int j = t; j < tau && j < t + n_step; ++j) {
          const std::size_t k = static_cast<std::size_t>(j * batch + i);
          y += discount * b.rewards[k];
          discount *= cfg.gamma;
          const bool stop = b.dones[k] > 0 || j + 1 == tau || j + 1 == t + n_step || b.mask[k + batch] == 0;
          if (stop) {
            y += discount * (1 - b.dones[k]) * bootstrap(j, i);
            break;
          }
        }
        const std::size_t k = static_cast<std::size_t>(t * batch + i);
        const double d = q[k * na + b.actions[k]] - y;
        loss += b.mask[k] * d * d;
        weight += b.mask[k];
      }
    const UpdateStats stats = learner.update(b);
    EXPECT_NEAR(stats.loss, loss / weight, 1e-5) << "n_step " << n_step;
    EXPECT_GT(stats.flops, 0);
  }
}

// Repeated updates on one fixed batch with a frozen target fit it: the TD loss falls.
TEST(DoubleQLearner, RepeatedUpdatesFitAFixedBatch) {
  const NetworkConfig net = small_network();
  UpdateConfig cfg;
  cfg.polyak = 0.0;  // frozen target: a fixed regression problem
  cfg.learning_rate = 3e-3;
  cfg.loss = LossKind::huber;
  cfg.clip_norm = 10.0;
  DoubleQLearner learner(net, cfg, 5);
  Rng rng(6);
  const SequenceBatch b = random_batch(net, 4, 8, rng);
  const std::vector<float> target_before(learner.target().params().values().begin(),
                                         learner.target().params().values().end());
  const double first = learner.update(b).loss;
  double last = first;
  for (int i = 0; i < 300; ++i) last = learner.update(b).loss;
  EXPECT_LT(last, 0.1 * first) << first << " -> " << last;
  EXPECT_TRUE(std::equal(target_before.begin(), target_before.end(), learner.target().params().values().begin()));
}

TEST(DoubleQLearner, PolyakMovesTheTargetTowardsTheOnlineNetwork) {
  const NetworkConfig net = small_network();
  UpdateConfig cfg;
  cfg.polyak = 0.25;
  DoubleQLearner learner(net, cfg, 7);
  Rng rng(8);
  const SequenceBatch b = random_batch(net, 3, 2, rng);
  const std::vector<float> before(learner.target().params().values().begin(), learner.target().params().values().end());
  learner.update(b);
  const auto online = learner.online().params().values();
  const auto target = learner.target().params().values();
  for (std::size_t i = 0; i < before.size(); i += 97)
    EXPECT_NEAR(target[i], 0.75f * before[i] + 0.25f * online[i], 1e-6);
}

TEST(DoubleQLearner, RejectsMalformedBatches) {
  DoubleQLearner learner(small_network(), UpdateConfig{}, 1);
  Rng rng(9);
  SequenceBatch b = random_batch(small_network(), 3, 2, rng);
  b.actions.pop_back();
  EXPECT_THROW(learner.update(b), Error);
  b = random_batch(small_network(), 3, 2, rng);
  b.actions[0] = 3;
  EXPECT_THROW(learner.update(b), Error);
}

}  // namespace
}  // namespace hernav::rl
