// One greedy run gives both collision rules: cut at its first collision, an episode played with
// collisions not fatal is the episode the thesis's rule plays; episodes drawn as data are the
// ones evaluate_greedy draws; eval writes a row per episode.
#include <gtest/gtest.h>

#include <fstream>

#include "hernav/ae/encoder.hpp"
#include "hernav/core/error.hpp"
#include "hernav/core/files.hpp"
#include "hernav/rl/agent.hpp"
#include "hernav/rl/agent_checkpoint.hpp"
#include "hernav/rl/agent_setup.hpp"
#include "hernav/rl/evaluation.hpp"
#include "hernav/task/episode_file.hpp"
#include "rl_test_support.hpp"

namespace hernav {
namespace {

TEST(GreedyEvaluation, OneRunUnderTheLenientRuleGivesTheThesisRulesEpisodes) {
  test::TinyAgentSetup s("eval_rules");
  task::NavTask thesis(s.sim, rl::evaluation_rules(s.task)), lenient(s.sim, rl::collisions_not_fatal(s.task));
  const rl::NetworkConfig network = rl::network_for(s.rl, s.ae_model.latent, thesis.action_count());
  rl::DrqnNetwork net(network, 6);  // untrained: it bumps into walls often, which is the point
  ae::FrozenEncoder encoder(RunFiles(s.run_dir).ae_best());
  task::LatentTable latents(network.latent);
  rl::encode_all_poses(thesis.sim(), encoder, latents);
  rl::Agent agent(net, rl::layout_for(network, s.sim.grid_size, s.task.success_distance), latents);
  const auto direct = rl::evaluate_greedy(thesis, agent, 40, 77, task::GoalSet::any);
  const auto drawn = rl::draw_evaluation_episodes(lenient, 40, 77, task::GoalSet::any);
  const rl::GreedyOutcomes both = rl::evaluate_episodes(lenient, agent, drawn);
  ASSERT_EQ(both.thesis.size(), direct.size());
  int collisions = 0, successes = 0, lenient_successes = 0;
  for (std::size_t k = 0; k < direct.size(); ++k) {
    const auto &a = direct[k], &b = both.thesis[k], &n = both.collisions_not_fatal[k];
    EXPECT_EQ(b.episode.start_pose, a.episode.start_pose) << k;
    EXPECT_EQ(b.episode.goal_cell, a.episode.goal_cell) << k;
    EXPECT_EQ(b.episode.previous_action, a.episode.previous_action) << k;
    EXPECT_EQ(b.actions, a.actions) << k;
    EXPECT_EQ(b.poses, a.poses) << k;
    EXPECT_EQ(b.success, a.success) << k;
    EXPECT_EQ(b.collision, a.collision) << k;
    EXPECT_EQ(b.timeout, a.timeout) << k;
    EXPECT_EQ(b.steps, a.steps) << k;
    EXPECT_DOUBLE_EQ(b.path_m, a.path_m) << k;
    collisions += a.collision;
    successes += a.success;
    lenient_successes += n.success;
    EXPECT_GE(n.steps, b.steps);
    if (a.success) {
      EXPECT_TRUE(n.success) << k;  // a success without a collision is one under both rules
    }
  }
  EXPECT_GT(collisions, 0) << "the comparison needs episodes that collide";
  EXPECT_GE(lenient_successes, successes);
  // Each task is refused by the function made for the other rule.
  EXPECT_THROW(rl::evaluate_episodes(thesis, agent, drawn), Error);
  EXPECT_THROW(rl::evaluate_greedy(lenient, agent, 1, 77, task::GoalSet::any), Error);
}

TEST(GreedyEvaluation, TheOracleNeverCollidesAndTheBlindAgentSeesNoImage) {
  test::TinyAgentSetup s("eval_oracle");
  task::NavTask lenient(s.sim, rl::collisions_not_fatal(s.task));
  const rl::NetworkConfig network = rl::network_for(s.rl, s.ae_model.latent, lenient.action_count());
  rl::DrqnNetwork net(network, 6);  // untrained, as above: it collides without the mask
  ae::FrozenEncoder encoder(RunFiles(s.run_dir).ae_best());
  task::LatentTable latents(network.latent);
  rl::encode_all_poses(lenient.sim(), encoder, latents);
  rl::Agent agent(net, rl::layout_for(network, s.sim.grid_size, s.task.success_distance), latents);
  const auto episodes = rl::draw_evaluation_episodes(lenient, 40, 77, task::GoalSet::any);
  int collisions = 0;
  for (const auto& r : rl::evaluate_episodes(lenient, agent, episodes).thesis) collisions += r.collision;
  EXPECT_GT(collisions, 0);
  agent.set_oracle(true);
  Rng rng(3);
  for (const auto& r : rl::evaluate_episodes(lenient, agent, episodes).collisions_not_fatal) {
    EXPECT_EQ(r.first_collision_step, 0);
    EXPECT_FALSE(r.collision);
  }
  // ε-random choices of the oracle avoid blocked moves too.
  lenient.begin(episodes.front());
  for (int t = 0; t < 200 && !lenient.over(); ++t) {
    agent.observe(0, lenient);
    agent.forward();
    EXPECT_FALSE(lenient.step(agent.choose(0, 1.0, rng)).collided) << t;
  }
  // Blind: the code's inputs are zeros, and its network is another network by name.
  auto blind_rl = s.rl;
  blind_rl.inputs = rl::AgentInputs::blind;
  const rl::NetworkConfig blind = rl::network_for(blind_rl, s.ae_model.latent, lenient.action_count());
  const task::ObservationLayout layout = rl::layout_for(blind, s.sim.grid_size, s.task.success_distance);
  EXPECT_FALSE(layout.image);
  EXPECT_TRUE(layout.position);
  std::vector<float> x(static_cast<std::size_t>(layout.size()), -1.0f);
  lenient.observe(layout, latents, x.data());
  for (int k = 0; k < layout.latent; ++k) EXPECT_EQ(x[static_cast<std::size_t>(k)], 0.0f) << k;
  EXPECT_NE(rl::network_description(blind), rl::network_description(network));
}

TEST(GreedyEvaluation, EvalWritesARowPerEpisodeAndPlaysAnEpisodesFile) {
  test::TinyAgentSetup s("eval_table");
  s.rl.train.episodes = 4;
  test::train_agent(s, 3);
  // An episodes file of the run's room, played twice: the same episodes, the same outcomes.
  const auto file = s.run_dir / "episodes.json";
  {
    const task::NavTask task(s.sim, s.task);
    task::EpisodeDrawConfig draw;
    draw.per_room = 9;
    draw.bin_edges_m = {0.5, 1.0, 1.5};
    task::write_episode_file(file, task, task::draw_episode_set(task, draw), draw);
  }
  rl::EvalRequest request;
  request.episodes_file = file;
  request.output = s.run_dir / "first";
  const auto first = test::evaluate(s, request);
  request.output = s.run_dir / "second";
  const auto second = test::evaluate(s, request);
  EXPECT_EQ(first.metrics.episodes, 9);
  EXPECT_EQ(read_file(RunFiles::episode_table(first.output)), read_file(RunFiles::episode_table(second.output)));
  EXPECT_EQ(first.episodes_file_crc32, task::crc32_hex(file));
  // episodes.csv: a header and nine rows whose outcomes give eval.json's rates under both rules.
  std::ifstream csv(RunFiles::episode_table(first.output));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("episode,scene,room,start_cell,start_heading,goal_cell", 0), 0u) << line;
  int rows = 0, successes = 0, lenient_successes = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    for (std::size_t from = 0, to; from <= line.size(); from = to + 1) {
      to = std::min(line.find(',', from), line.size());
      cells.push_back(line.substr(from, to - from));
    }
    ASSERT_EQ(cells.size(), 21u) << line;
    ++rows;
    successes += cells[12] == "success";           // outcome
    lenient_successes += cells[16] == "success";   // outcome_collisions_not_fatal
  }
  EXPECT_EQ(rows, 9);
  EXPECT_NEAR(first.metrics.success_rate, successes / 9.0, 1e-12);
  EXPECT_NEAR(first.metrics_collisions_not_fatal.success_rate, lenient_successes / 9.0, 1e-12);
  const std::string json = read_file(RunFiles::metrics(first.output));
  EXPECT_NE(json.find("\"collisions_not_fatal\": {\"episodes\": 9"), std::string::npos) << json;
  EXPECT_NE(json.find("\"crc32\": \"" + first.episodes_file_crc32 + "\""), std::string::npos) << json;
  // A file and scenes, a count or goals together are refused.
  request.episodes = 3;
  EXPECT_THROW(test::evaluate(s, request), Error);
}

}  // namespace
}  // namespace hernav
