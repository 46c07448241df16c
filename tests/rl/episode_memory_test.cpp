// The inputs that remember the episode, the visit memory and the map's way, reach the network the
// same way acting and from the replay: NavTask::observe builds them from the episode's poses, the
// replay from the stored steps.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/rl/latent_cache.hpp"
#include "hernav/rl/replay.hpp"
#include "hernav/task/nav_task.hpp"
#include "hernav/task/way_map.hpp"
#include "../sim/sim_test_support.hpp"

namespace hernav::rl {
namespace {

struct Walk {
  Episode lived;
  std::vector<std::vector<float>> acted;  // the observation before each step, and after the last
};

// A random walk of at least `min_steps` steps, observed as an agent would be.
Walk random_walk(task::NavTask& episodes, const task::ObservationLayout& layout, const task::LatentTable& latents,
                 Rng& rng, int min_steps) {
  Walk w;
  do {
    episodes.reset(rng);
    w = Walk();
    w.lived.scene = 0;
    w.lived.goal = episodes.state().goal.cast<float>();
    w.lived.first_previous_action = episodes.state().previous_action;
    while (!episodes.over()) {
      w.acted.emplace_back(static_cast<std::size_t>(layout.size()));
      episodes.observe(layout, latents, w.acted.back().data());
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
      w.lived.steps.push_back(s);
    }
    w.acted.emplace_back(static_cast<std::size_t>(layout.size()));
    episodes.observe(layout, latents, w.acted.back().data());
  } while (w.lived.length() < min_steps);
  return w;
}

// The replay's observations of the walk from step `from` on, o_from .. o_length (a sequence that
// starts there), expected equal to the acted ones.
void expect_replayed_as_acted(const Walk& w, const task::ObservationLayout& layout, const task::LatentTable& latents,
                              Rng& rng, int from = 0) {
  ReplayConfig config;
  config.sequence_length = w.lived.length();
  HerConfig her;
  her.enabled = false;
  task::TaskConfig rules_config;
  SequenceReplay replay(config, her, task::TaskRules(rules_config));
  replay.add(w.lived, rng);
  SequenceSample sample;
  sample.goal = w.lived.goal;
  sample.start = sample.window_start = from;
  SequenceBatch batch;
  replay.fill({sample}, layout, latents, batch);
  for (int t = from; t <= w.lived.length(); ++t) {
    const float* replayed = batch.inputs.data() + static_cast<std::size_t>(t - from) * static_cast<std::size_t>(layout.size());
    const std::vector<float>& acted_t = w.acted[static_cast<std::size_t>(t)];
    for (int k = 0; k < layout.size(); ++k) EXPECT_NEAR(replayed[k], acted_t[static_cast<std::size_t>(k)], 1e-6) << t << ", " << k;
  }
}

TEST(EpisodeMemory, TheReplayRebuildsTheVisitMemoryTheAgentActedOn) {
  task::NavTask episodes(test::small_room_config(), task::TaskConfig{});
  const sim::NavGrid& grid = *episodes.sim().world(0).grid;
  task::LatentTable latents(1);
  latents.add_scene(grid.pose_count());
  for (int p = 0; p < grid.pose_count(); ++p) latents.code(0, p)[0] = float(p);
  const task::ObservationLayout layout{1, true, 3, task::GoalFrame::agent, true, 0, task::kVisitInputs,
                                       static_cast<float>(episodes.sim().config().grid_size)};
  Rng rng(21);
  // A random walk long enough to come back to cells it has been in.
  const Walk w = random_walk(episodes, layout, latents, rng, 20);
  expect_replayed_as_acted(w, layout, latents, rng);
  bool remembered = false;
  for (const std::vector<float>& o : w.acted) remembered = remembered || o[1] > 0;  // a return to a cell
  EXPECT_TRUE(remembered) << "the walk came back to a cell, so the memory was not all zeros";
}

TEST(EpisodeMemory, TheReplayRebuildsTheMapsWayTheAgentActedOn) {
  sim::SimConfig sim = test::small_room_config();
  sim.camera.depth = true;
  sim.camera.pitch_deg = -45;
  task::TaskConfig rules;  // collisions not fatal: a walk collides and goes on, so the map keeps them
  rules.collision_ends_episode = false;
  task::NavTask episodes(sim, rules);
  const sim::NavGrid& grid = *episodes.sim().world(0).grid;
  task::LatentTable latents(1);
  latents.add_scene(grid.pose_count());
  close_all_poses(episodes.sim(), latents);
  task::ObservationLayout layout{1, true, 3, task::GoalFrame::agent, true, 0, 0, static_cast<float>(sim.grid_size)};
  layout.way = task::kWayInputs;
  layout.success_m = static_cast<float>(rules.success_distance);
  Rng rng(5);
  std::set<int> ways;
  bool collided = false;
  for (int walk = 0; walk < 3; ++walk) {
    const Walk w = random_walk(episodes, layout, latents, rng, 25);
    expect_replayed_as_acted(w, layout, latents, rng);
    // A sequence that starts mid-episode: the map of the steps before it, restored.
    expect_replayed_as_acted(w, layout, latents, rng, w.lived.length() / 2);
    for (const EpisodeStep& s : w.lived.steps) collided = collided || s.collided;
    for (const std::vector<float>& o : w.acted)  // the way comes right after the code here
      for (int k = 0; k < task::kWayInputs; ++k)
        if (o[static_cast<std::size_t>(layout.latent + k)] == 1.0f) ways.insert(k);
  }
  EXPECT_TRUE(collided) << "the walks collided, so the replay had collided moves to rebuild";
  EXPECT_GE(ways.size(), 3u) << "the way pointed more than one way over the walks";
}

}  // namespace
}  // namespace hernav::rl
