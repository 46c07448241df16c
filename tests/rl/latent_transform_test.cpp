// The agent's latent transform (rl.train.latent_components): standardising fits each dimension,
// projecting keeps the leading principal axes whitened, and a projected agent trains, resumes,
// is saved and evaluated with it, and is refused by a config that asks for another input size.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <string>

#include "hernav/core/error.hpp"
#include "hernav/core/run_files.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/latent_transform.hpp"
#include "rl_test_support.hpp"

namespace hernav {
namespace {

// `poses` codes of `dim` numbers: 3 x a along u, 1.5 x b along v (a, b standard normal, u and v
// orthonormal), plus noise of 0.05, so the two leading axes are u and v in that order.
task::LatentTable planar_codes(int poses, int dim, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  std::mt19937 gen(7);
  std::normal_distribution<double> normal;
  task::LatentTable table(dim);
  const int scene = table.add_scene(poses);
  for (int p = 0; p < poses; ++p) {
    const double a = normal(gen), b = normal(gen);
    for (int d = 0; d < dim; ++d)
      table.code(scene, p)[d] = static_cast<float>(3.0 * a * u(d) + 1.5 * b * v(d) + 0.05 * normal(gen) + 0.5 * d);
  }
  return table;
}

TEST(LatentTransform, StandardisesEachDimensionOverTheFittedScenesOnly) {
  task::LatentTable table(2);
  const int first = table.add_scene(3), second = table.add_scene(1);
  const float codes[3][2] = {{1, 10}, {2, 10}, {3, 16}};
  for (int p = 0; p < 3; ++p) std::copy_n(codes[p], 2, table.code(first, p));
  table.code(second, 0)[0] = 100;  // not a training scene: it must not move the statistics
  table.code(second, 0)[1] = -100;
  const rl::LatentTransform t = rl::LatentTransform::fit(table, 1, /*standardize=*/true, /*components=*/0);
  ASSERT_EQ(t.mean.size(), 2u);
  EXPECT_FLOAT_EQ(t.mean[0], 2.0f);
  EXPECT_FLOAT_EQ(t.mean[1], 12.0f);
  EXPECT_FLOAT_EQ(t.stddev[0], std::sqrt(2.0f / 3));
  EXPECT_FLOAT_EQ(t.stddev[1], std::sqrt(8.0f));  // (4 + 4 + 16) / 3
  EXPECT_FALSE(t.projects());
  const task::LatentTable out = t.apply(table);
  ASSERT_EQ(out.dim(), 2);
  ASSERT_EQ(out.poses(1), 1);
  EXPECT_FLOAT_EQ(out.code(1, 0)[0], (100 - 2.0f) / std::sqrt(2.0f / 3));
  EXPECT_FLOAT_EQ(out.code(0, 2)[1], 4 / std::sqrt(8.0f));
  // Neither standardising nor projecting: codes pass unchanged.
  const rl::LatentTransform none = rl::LatentTransform::fit(table, 1, false, 0);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.apply(table).code(1, 0)[1], -100.0f);
}

TEST(LatentTransform, KeepsTheLeadingPrincipalAxesEachWithUnitVariance) {
  const int dim = 6, poses = 500;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dim), v = Eigen::VectorXd::Zero(dim);
  u << 1, 2, 0, -1, 0, 1;
  v << 0, 1, 1, 2, -1, -1;
  u.normalize();
  v -= v.dot(u) * u;
  v.normalize();
  const task::LatentTable table = planar_codes(poses, dim, u, v);
  const rl::LatentTransform t = rl::LatentTransform::fit(table, 1, /*standardize=*/false, /*components=*/2);
  ASSERT_TRUE(t.projects());
  ASSERT_EQ(t.components.rows(), 2);
  ASSERT_EQ(t.components.cols(), dim);
  for (float s : t.stddev) EXPECT_EQ(s, 1.0f);  // not standardised
  // The first row points along u (the larger spread), the second along v; each row's length is
  // one over its axis's spread (about 3 and 1.5).
  const Eigen::VectorXd first = t.components.row(0).transpose().cast<double>();
  const Eigen::VectorXd second = t.components.row(1).transpose().cast<double>();
  EXPECT_GT(std::abs(first.normalized().dot(u)), 0.999);
  EXPECT_GT(std::abs(second.normalized().dot(v)), 0.999);
  EXPECT_NEAR(1 / first.norm(), 3.0, 0.3);
  EXPECT_NEAR(1 / second.norm(), 1.5, 0.15);
  // An eigenvector's sign is fixed: each row's largest entry is positive.
  for (int k = 0; k < 2; ++k) {
    Eigen::Index largest = 0;
    t.components.row(k).cwiseAbs().maxCoeff(&largest);
    EXPECT_GT(t.components(k, largest), 0) << k;
  }
  // Over the fitted codes the outputs are centred, uncorrelated and of unit variance.
  const task::LatentTable out = t.apply(table);
  ASSERT_EQ(out.dim(), 2);
  Eigen::MatrixXd y(poses, 2);
  for (int p = 0; p < poses; ++p) y.row(p) << out.code(0, p)[0], out.code(0, p)[1];
  EXPECT_LT(y.colwise().mean().cwiseAbs().maxCoeff(), 1e-5);
  const Eigen::MatrixXd covariance = y.transpose() * y / poses;
  EXPECT_LT((covariance - Eigen::MatrixXd::Identity(2, 2)).cwiseAbs().maxCoeff(), 1e-4);
  // One code through the per-code path equals its row of the table's.
  float one[2];
  t.apply(table.code(0, 17), dim, one);
  EXPECT_EQ(one[0], out.code(0, 17)[0]);
  EXPECT_EQ(one[1], out.code(0, 17)[1]);
}

TEST(LatentTransform, RefusesAComponentCountOrACodeSizeItCannotServe) {
  const task::LatentTable table = planar_codes(20, 6, Eigen::VectorXd::Unit(6, 0), Eigen::VectorXd::Unit(6, 1));
  try {
    rl::LatentTransform::fit(table, 1, true, 7);
    ADD_FAILURE() << "7 components of a 6-number code were fitted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rl.train.latent_components"), std::string::npos) << e.what();
  }
  const rl::LatentTransform t = rl::LatentTransform::fit(table, 1, true, 3);
  float code[8] = {}, out[3];
  EXPECT_THROW(t.apply(code, 8, out), Error);
}

TEST(LatentTransform, AProjectedAgentResumesExactlyAndEvaluatesWithItsTransform) {
  test::TinyAgentSetup straight("pca_straight"), resumed("pca_resumed");
  for (auto* s : {&straight, &resumed}) {
    s->rl.train.episodes = 8;
    s->rl.train.warmup_transitions = 50;
    s->rl.train.updates_per_episode = 4;
    s->rl.train.latent_components = 8;  // of the encoder's 32
  }
  test::train_agent(straight, 5);
  test::train_agent(resumed, 5, /*stop_after=*/4);
  test::train_agent(resumed, 5);
  const auto a = nn::Checkpoint::load(RunFiles(straight.run_dir).agent_latest());
  const auto b = nn::Checkpoint::load(RunFiles(resumed.run_dir).agent_latest());
  EXPECT_GT(test::expect_identical_checkpoints(a, b), 20);
  ASSERT_TRUE(a.has("latents.components"));
  EXPECT_EQ(a.get("latents.components").shape, (std::vector<std::int64_t>{8, 32}));
  EXPECT_NE(a.get_text("agent.network").find("latent 8,"), std::string::npos) << a.get_text("agent.network");

  // Evaluation rebuilds the 8-number inputs from the checkpoint's transform.
  rl::EvalRequest request;
  request.episodes = 5;
  const rl::EvalResult result = test::evaluate(straight, request);
  EXPECT_EQ(result.outcomes.size(), 5u);
  // A config asking for the whole code describes another network: one clear error.
  straight.rl.train.latent_components = 0;
  try {
    test::evaluate(straight, request);
    ADD_FAILURE() << "an agent trained on 8 components was evaluated on 32 numbers";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("made for another network"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hernav
