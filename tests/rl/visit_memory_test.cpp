// The visit memory reaches the network the same way acting and from the replay: NavTask::observe
// builds it from the episode's poses, the replay from the stored positions.
#include <gtest/gtest.h>

#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/rl/replay.hpp"
#include "hernav/task/nav_task.hpp"
#include "../sim/sim_test_support.hpp"

namespace hernav::rl {
namespace {

TEST(VisitMemory, TheReplayRebuildsTheObservationsTheAgentActedOn) {
  task::NavTask episodes(test::small_room_config(), task::TaskConfig{});
  const sim::NavGrid& grid = *episodes.sim().world(0).grid;
  task::LatentTable latents(1);
  latents.add_scene(grid.pose_count());
  for (int p = 0; p < grid.pose_count(); ++p) latents.code(0, p)[0] = float(p);
  const task::ObservationLayout layout{1, true, 3, task::GoalFrame::agent, true, 0, task::kVisitInputs,
                                       static_cast<float>(episodes.sim().config().grid_size)};
  Rng rng(21);
  // A random walk long enough to come back to cells it has been in.
  Episode lived;
  std::vector<std::vector<float>> acted;
  do {
    episodes.reset(rng);
    lived = Episode();
    lived.scene = 0;
    lived.goal = episodes.state().goal.cast<float>();
    lived.first_previous_action = episodes.state().previous_action;
    acted.clear();
    while (!episodes.over()) {
      acted.emplace_back(static_cast<std::size_t>(layout.size()));
      episodes.observe(layout, latents, acted.back().data());
      const task::TaskState before = episodes.state();
      const int action = static_cast<int>(rng.below(3));
      const task::TaskStep step = episodes.step(action);
      EpisodeStep s;
      s.pose = before.agent.pose;
      s.next_pose = episodes.state().agent.pose;
      s.action = static_cast<std::uint8_t>(action);
      s.collided = step.collided;
      s.position = before.agent.position.cast<float>();
      s.next_position = episodes.state().agent.position.cast<float>();
      lived.steps.push_back(s);
    }
    acted.emplace_back(static_cast<std::size_t>(layout.size()));
    episodes.observe(layout, latents, acted.back().data());
  } while (lived.length() < 20);

  ReplayConfig config;
  config.sequence_length = lived.length();
  HerConfig her;
  her.enabled = false;
  task::TaskConfig rules_config;
  SequenceReplay replay(config, her, task::TaskRules(rules_config));
  replay.add(lived, rng);
  SequenceSample sample;
  sample.goal = lived.goal;
  SequenceBatch batch;
  replay.fill({sample}, layout, latents, batch);
  bool remembered = false;
  for (int t = 0; t <= lived.length(); ++t) {
    const float* replayed = batch.inputs.data() + static_cast<std::size_t>(t) * static_cast<std::size_t>(layout.size());
    const std::vector<float>& acted_t = acted[static_cast<std::size_t>(t)];
    for (int k = 0; k < layout.size(); ++k) EXPECT_NEAR(replayed[k], acted_t[static_cast<std::size_t>(k)], 1e-6) << t << ", " << k;
    remembered = remembered || acted_t[1] > 0;  // a return to a cell
  }
  EXPECT_TRUE(remembered) << "the walk came back to a cell, so the memory was not all zeros";
}

}  // namespace
}  // namespace hernav::rl
