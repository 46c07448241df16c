// Sequence replay of whole episodes (DRQN's bootstrapped random updates): a batch is B random
// sequences of tau steps, each from a random episode at a random start, the LSTM state zeroed.
// Short episodes are padded and masked, never dropped; rewards and ends are recomputed from
// positions and the sequence's goal by the task's rules, as the environment's steps are.
#pragma once
#include <deque>
#include <string>
#include <vector>

#include "hernav/core/rng.hpp"
#include "hernav/nn/checkpoint.hpp"
#include "hernav/rl/drqn_network.hpp"
#include "hernav/rl/episode.hpp"
#include "hernav/rl/her.hpp"
#include "hernav/rl/replay_config.hpp"
#include "hernav/task/observation.hpp"
#include "hernav/task/rules.hpp"

namespace hernav::rl {

// One sampled sequence: which episode, from which step, towards which goal. The LSTM starts at
// window_start (start minus the burn-in, where the episode allows); the loss starts at start.
struct SequenceSample {
  int episode = 0;
  int start = 0;
  int window_start = 0;
  Eigen::Vector2f goal{0, 0};
  bool relabelled = false;
};

class SequenceReplay {
 public:
  SequenceReplay(const ReplayConfig& config, const HerConfig& her, const task::TaskRules& rules);
  // With held-out goals: HER relabels only with goals this allows (her.hpp).
  void set_goal_filter(GoalAllowed allowed) { allowed_ = std::move(allowed); }

  // Stores an episode (and, for the thesis's HER, its k relabelled copies).
  void add(const Episode& episode, Rng& rng);
  std::size_t transitions() const { return transitions_; }
  std::size_t episode_count() const { return episodes_.size(); }
  const Episode& episode(int i) const { return episodes_[static_cast<std::size_t>(i)]; }

  std::vector<SequenceSample> sample(Rng& rng) const;
  // Rewards, true ends and the mask of one sequence (window() entries each).
  void targets(const SequenceSample& sample, float* rewards, float* dones, float* mask) const;
  // The batch for these samples: observations of window() + 1 steps, actions, rewards, ends, mask.
  void fill(const std::vector<SequenceSample>& samples, const task::ObservationLayout& layout,
            const task::LatentTable& latents,
            SequenceBatch& batch) const;

  void save(nn::Checkpoint& checkpoint, const std::string& prefix) const;
  void load(const nn::Checkpoint& checkpoint, const std::string& prefix);

 private:
  ReplayConfig config_;
  HerConfig her_;
  task::TaskRules rules_;
  GoalAllowed allowed_;
  std::deque<Episode> episodes_;
  std::size_t transitions_ = 0;
  mutable task::WayMap way_map_;  // fill()'s scratch for the map's way (rl.map_way)
};

}  // namespace hernav::rl
