#include "hernav/rl/replay.hpp"

#include <algorithm>
#include <cstring>

#include "hernav/core/error.hpp"
#include "hernav/sim/nav_grid.hpp"
#include "hernav/task/way_map.hpp"

namespace hernav::rl {

SequenceReplay::SequenceReplay(const ReplayConfig& config, const HerConfig& her, const task::TaskRules& rules)
    : config_(config), her_(her), rules_(rules) {}

void SequenceReplay::add(const Episode& episode, Rng& rng) {
  if (episode.length() == 0) return;
  std::vector<Episode> incoming{episode};
  if (her_.enabled && her_.strategy == HerStrategy::thesis) {
    auto copies = thesis_copies(episode, her_.k, rules_, rng, allowed_);
    incoming.insert(incoming.end(), std::make_move_iterator(copies.begin()), std::make_move_iterator(copies.end()));
  }
  for (auto& e : incoming) {
    transitions_ += static_cast<std::size_t>(e.length());
    episodes_.push_back(std::move(e));
  }
  while (transitions_ > static_cast<std::size_t>(config_.capacity) && episodes_.size() > 1) {
    transitions_ -= static_cast<std::size_t>(episodes_.front().length());
    episodes_.pop_front();
  }
}

std::vector<SequenceSample> SequenceReplay::sample(Rng& rng) const {
  if (episodes_.empty()) fail("replay: sampled before any episode was stored");
  const bool relabel_now = her_.enabled && her_.strategy != HerStrategy::thesis && her_.k > 0;
  const double relabel_probability = relabel_now ? double(her_.k) / double(her_.k + 1) : 0.0;
  std::vector<SequenceSample> samples(static_cast<std::size_t>(config_.batch_size));
  for (auto& s : samples) {
    s.episode = static_cast<int>(rng.below(episodes_.size()));
    const Episode& e = episodes_[static_cast<std::size_t>(s.episode)];
    const int last_start = std::max(0, e.length() - config_.sequence_length);
    s.start = static_cast<int>(rng.below(static_cast<std::uint64_t>(last_start + 1)));
    s.window_start = std::max(0, s.start - config_.burn_in);
    s.goal = e.goal;
    if (relabel_now && rng.chance(relabel_probability))
      if (const auto goal = relabelled_goal(her_.strategy, e, s.start, rng, allowed_)) {
        s.goal = *goal;
        s.relabelled = true;
      }
  }
  return samples;
}

void SequenceReplay::targets(const SequenceSample& sample, float* rewards, float* dones, float* mask) const {
  const Episode& e = episodes_[static_cast<std::size_t>(sample.episode)];
  const int length = config_.window();
  bool ended = false;
  int last = -1;
  for (int i = 0; i < length; ++i) {
    const int t = sample.window_start + i;
    rewards[i] = dones[i] = mask[i] = 0.0f;
    if (ended || t >= e.length()) continue;
    const EpisodeStep& step = e.steps[static_cast<std::size_t>(t)];
    const bool stopped = rules_.is_stop(step.action);
    rewards[i] = static_cast<float>(
        rules_.reward(e.scene, step.position, step.next_position, sample.goal, step.collided, stopped));
    const bool done = rules_.terminal(rules_.reached(e.scene, step.next_position, sample.goal), step.collided, stopped);
    dones[i] = done ? 1.0f : 0.0f;
    // Burn-in steps (before the sequence's start) warm the LSTM up but carry no loss.
    const bool in_loss = t >= sample.start && t < sample.start + config_.sequence_length;
    mask[i] = in_loss ? 1.0f : 0.0f;
    if (in_loss) last = i;
    ended = done;  // nothing after a true end belongs to this goal's episode
  }
  if (config_.loss_steps == LossSteps::last)
    for (int i = 0; i < length; ++i) mask[i] = i == last ? 1.0f : 0.0f;
}

void SequenceReplay::fill(const std::vector<SequenceSample>& samples, const task::ObservationLayout& layout,
                          const task::LatentTable& latents, SequenceBatch& batch) const {
  const int tau = config_.window();
  const int b_count = static_cast<int>(samples.size());
  const int width = layout.size();
  batch.inputs.resize({tau + 1, b_count, width});
  batch.inputs.zero();
  batch.actions.assign(static_cast<std::size_t>(tau * b_count), 0);
  batch.rewards.assign(static_cast<std::size_t>(tau * b_count), 0.0f);
  batch.dones.assign(static_cast<std::size_t>(tau * b_count), 0.0f);
  batch.mask.assign(static_cast<std::size_t>(tau * b_count), 0.0f);
  std::vector<float> rewards(static_cast<std::size_t>(tau)), dones(rewards.size()), mask(rewards.size());
  std::vector<Eigen::Vector2f> path;  // the episode's positions, for the visit memory
  float visits[task::kVisitInputs];
  float way[task::kWayInputs];
  task::WayMap& way_map = way_map_;
  for (int b = 0; b < b_count; ++b) {
    const SequenceSample& s = samples[static_cast<std::size_t>(b)];
    const Episode& e = episodes_[static_cast<std::size_t>(s.episode)];
    targets(s, rewards.data(), dones.data(), mask.data());
    if (layout.visits > 0) {
      // Positions up to the window's last observation: all the memory there looks back on.
      const int last = std::min(e.length(), s.window_start + tau);
      path.clear();
      for (int t = 0; t < last; ++t) path.push_back(e.steps[static_cast<std::size_t>(t)].position);
      path.push_back(last < e.length() ? e.steps[static_cast<std::size_t>(last)].position : e.steps.back().next_position);
    }
    for (int i = 0; i < tau; ++i) {
      const std::size_t k = static_cast<std::size_t>(i * b_count + b);
      batch.rewards[k] = rewards[static_cast<std::size_t>(i)];
      batch.dones[k] = dones[static_cast<std::size_t>(i)];
      batch.mask[k] = mask[static_cast<std::size_t>(i)];
      const int t = s.window_start + i;
      if (t < e.length()) batch.actions[k] = e.steps[static_cast<std::size_t>(t)].action;
    }
    // The map's way as NavTask::observe built it: each pose's closed moves and the moves that
    // collided, each known from its step on; made once per episode, then restored to each step.
    const auto pose_at = [&](int t) { return t < e.length() ? e.steps[static_cast<std::size_t>(t)].pose : e.steps.back().next_pose; };
    const auto position_at = [&](int t) {
      return t < e.length() ? e.steps[static_cast<std::size_t>(t)].position : e.steps.back().next_position;
    };
    if (layout.way > 0) {
      if (!e.way_mapped) {
        way_map.begin(e.steps.front().position, layout.cell_m);
        for (int t = 0; t <= e.length(); ++t) {
          if (t > 0) {
            const EpisodeStep& before = e.steps[static_cast<std::size_t>(t - 1)];
            if (before.collided)
              way_map.collided(before.position,
                               task::move_direction(before.action, sim::NavGrid::pose_heading(before.pose)), t);
          }
          way_map.see(position_at(t), latents.closed_moves(e.scene, pose_at(t)), t);
        }
        e.way_closures = way_map.closures();
        e.way_mapped = true;
      }
      way_map.restore(e.steps.front().position, layout.cell_m, e.way_closures);
      for (int t = 0; t < s.window_start; ++t) way_map.stand_in(position_at(t));
    }
    // Observations o_w .. o_{w+window}; o_t for t = length is the state after the last step.
    for (int i = 0; i <= tau; ++i) {
      const int t = s.window_start + i;
      if (t > e.length()) break;
      float* out = batch.inputs.data() + (static_cast<std::size_t>(i) * static_cast<std::size_t>(b_count) + static_cast<std::size_t>(b)) * static_cast<std::size_t>(width);
      const int pose = pose_at(t);
      const int heading = sim::NavGrid::pose_heading(pose);
      if (layout.visits > 0) task::write_visits(path.data(), t + 1, heading, layout.cell_m, visits);
      const float* visit_memory = layout.visits > 0 ? visits : nullptr;
      if (layout.way > 0) {
        way_map.stand_in(position_at(t));
        way_map.write_way(position_at(t), heading, s.goal, layout.success_m, t, way);
      }
      const float* map_way = layout.way > 0 ? way : nullptr;
      const int previous_action = t < e.length() ? e.previous_action(t) : e.steps.back().action;
      task::write_observation(layout, latents.code(e.scene, pose), position_at(t), heading, s.goal, previous_action, out,
                              visit_memory, map_way);
    }
  }
  batch.h0 = nn::Tensor<float>();
  batch.c0 = nn::Tensor<float>();
  if (!config_.stored_state) return;
  // The state the agent had before each sequence's first step (R2D2's stored state).
  const Episode& first = episodes_[static_cast<std::size_t>(samples.front().episode)];
  if (first.h.empty()) fail("replay: rl.replay.stored_state is on but the episodes carry no LSTM state");
  const std::size_t hidden = first.h.size() / static_cast<std::size_t>(first.length());
  batch.h0.resize({b_count, static_cast<int>(hidden)});
  batch.c0.resize({b_count, static_cast<int>(hidden)});
  for (int b = 0; b < b_count; ++b) {
    const SequenceSample& s = samples[static_cast<std::size_t>(b)];
    const Episode& e = episodes_[static_cast<std::size_t>(s.episode)];
    const std::size_t at = static_cast<std::size_t>(s.window_start) * hidden;
    std::copy_n(e.h.data() + at, hidden, batch.h0.data() + static_cast<std::size_t>(b) * hidden);
    std::copy_n(e.c.data() + at, hidden, batch.c0.data() + static_cast<std::size_t>(b) * hidden);
  }
}

void SequenceReplay::save(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  // Flat arrays: per episode a header row, per step a row.
  std::vector<std::int32_t> heads, steps;
  std::vector<float> goals, positions;
  for (const auto& e : episodes_) {
    heads.insert(heads.end(), {e.scene, e.first_previous_action, e.relabelled ? 1 : 0, e.length()});
    goals.insert(goals.end(), {e.goal.x(), e.goal.y()});
    for (const auto& s : e.steps) {
      steps.insert(steps.end(), {s.pose, s.next_pose, s.action, s.collided ? 1 : 0});
      positions.insert(positions.end(), {s.position.x(), s.position.y(), s.next_position.x(), s.next_position.y()});
    }
  }
  const auto n = static_cast<std::int64_t>(episodes_.size());
  const auto m = static_cast<std::int64_t>(transitions_);
  checkpoint.put_array<std::int32_t>(prefix + "episodes", heads, {n, 4});
  checkpoint.put_array<float>(prefix + "goals", goals, {n, 2});
  checkpoint.put_array<std::int32_t>(prefix + "steps", steps, {m, 4});
  checkpoint.put_array<float>(prefix + "positions", positions, {m, 4});
  if (config_.stored_state) {
    std::vector<float> h, c;
    for (const auto& e : episodes_) h.insert(h.end(), e.h.begin(), e.h.end()), c.insert(c.end(), e.c.begin(), e.c.end());
    checkpoint.put_array<float>(prefix + "state.h", h, {static_cast<std::int64_t>(h.size())});
    checkpoint.put_array<float>(prefix + "state.c", c, {static_cast<std::int64_t>(c.size())});
  }
}

void SequenceReplay::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  const auto& head_entry = checkpoint.get(prefix + "episodes");
  const auto& step_entry = checkpoint.get(prefix + "steps");
  if (head_entry.shape.size() != 2 || step_entry.shape.size() != 2) fail("checkpoint: replay arrays have the wrong rank");
  const auto n = static_cast<std::size_t>(head_entry.shape[0]);
  const auto m = static_cast<std::size_t>(step_entry.shape[0]);
  std::vector<std::int32_t> heads(n * 4), steps(m * 4);
  std::vector<float> goals(n * 2), positions(m * 4);
  checkpoint.read_array<std::int32_t>(prefix + "episodes", heads);
  checkpoint.read_array<float>(prefix + "goals", goals);
  checkpoint.read_array<std::int32_t>(prefix + "steps", steps);
  checkpoint.read_array<float>(prefix + "positions", positions);
  episodes_.clear();
  transitions_ = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Episode e;
    e.scene = heads[4 * i];
    e.first_previous_action = heads[4 * i + 1];
    e.relabelled = heads[4 * i + 2] != 0;
    const auto length = static_cast<std::size_t>(heads[4 * i + 3]);
    if (at + length > m) fail("checkpoint: replay episodes run past their steps");
    e.goal = {goals[2 * i], goals[2 * i + 1]};
    for (std::size_t j = 0; j < length; ++j, ++at) {
      EpisodeStep s;
      s.pose = steps[4 * at];
      s.next_pose = steps[4 * at + 1];
      s.action = static_cast<std::uint8_t>(steps[4 * at + 2]);
      s.collided = steps[4 * at + 3] != 0;
      s.position = {positions[4 * at], positions[4 * at + 1]};
      s.next_position = {positions[4 * at + 2], positions[4 * at + 3]};
      e.steps.push_back(s);
    }
    transitions_ += length;
    episodes_.push_back(std::move(e));
  }
  if (at != m) fail("checkpoint: replay has ", m - at, " steps that belong to no episode");
  if (config_.stored_state && m > 0) {
    const auto total = static_cast<std::size_t>(checkpoint.get(prefix + "state.h").shape.at(0));
    if (total % m != 0) fail("checkpoint: replay states do not divide into its steps");
    const std::size_t hidden = total / m;
    std::vector<float> h(total), c(total);
    checkpoint.read_array<float>(prefix + "state.h", h);
    checkpoint.read_array<float>(prefix + "state.c", c);
    std::size_t offset = 0;
    for (auto& e : episodes_) {
      const std::size_t count = static_cast<std::size_t>(e.length()) * hidden;
      e.h.assign(h.begin() + static_cast<std::ptrdiff_t>(offset), h.begin() + static_cast<std::ptrdiff_t>(offset + count));
      e.c.assign(c.begin() + static_cast<std::ptrdiff_t>(offset), c.begin() + static_cast<std::ptrdiff_t>(offset + count));
      offset += count;
    }
  }
}

}  // namespace hernav::rl
