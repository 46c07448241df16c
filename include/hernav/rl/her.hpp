// Hindsight Experience Replay on sequences. Every replayed sequence has one goal throughout
// (the LSTM sees it at every step). Strategies:
//   thesis   the thesis's modified HER (algorithm 6): k stored copies per episode, each with the
//            position reached at a random step as its goal, cut where it first reaches it
//   final    the position the episode ended at
//   episode  the position reached at a random step of the episode
//   future   the position reached at a random step at or after the sequence's first step
// thesis relabels when an episode is stored (memory grows with k); the others relabel when a
// sequence is sampled, with probability k / (k + 1).
//
// With held-out goals (task.goal_split), a relabelled goal must be a training goal too: a reached
// position inside a validation block is drawn again (up to kRelabelTries draws), and when every
// draw falls there the sequence keeps its own goal (the thesis's copy is dropped).
#pragma once
#include <functional>
#include <optional>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/rl/episode.hpp"
#include "hernav/rl/her_config.hpp"
#include "hernav/task/rules.hpp"

namespace hernav::rl {

// Whether a position of scene `scene` may be a training goal; empty: every position may.
using GoalAllowed = std::function<bool(int scene, const Eigen::Vector2f& position)>;
constexpr int kRelabelTries = 8;

// The goal a sampled sequence starting at `start` is relabelled with (strategies other than
// thesis), or none when no draw gave an allowed one.
std::optional<Eigen::Vector2f> relabelled_goal(HerStrategy strategy, const Episode& episode, int start, Rng& rng,
                                               const GoalAllowed& allowed = {});

// The thesis's stored copies: k episodes whose goal is the position reached at a random step,
// each cut after the first step that reaches it (by the task's rules); fewer when some copy found
// no allowed goal.
std::vector<Episode> thesis_copies(const Episode& episode, int k, const task::TaskRules& rules, Rng& rng,
                                   const GoalAllowed& allowed = {});

}  // namespace hernav::rl
