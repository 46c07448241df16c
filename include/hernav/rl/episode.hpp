// One lived episode as the replay keeps it: poses and positions rather than frames (frames and
// latent codes are looked up by pose), so the replay of a whole training run stays small.
#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "hernav/task/way_map.hpp"

namespace hernav::rl {

struct EpisodeStep {
  std::int32_t pose = 0;       // pose before the action
  std::int32_t next_pose = 0;  // pose after it (the same pose when the move was blocked)
  std::uint8_t action = 0;
  bool collided = false;
  Eigen::Vector2f position{0, 0};
  Eigen::Vector2f next_position{0, 0};
};

struct Episode {
  std::int32_t scene = 0;
  Eigen::Vector2f goal{0, 0};
  std::int32_t first_previous_action = 0;  // the random "previous action" of the first step (algorithm 5)
  bool relabelled = false;                 // a stored HER copy (the thesis's strategy)
  std::vector<EpisodeStep> steps;
  // With stored recurrent state (R2D2): the LSTM's (h, c) before each step, hidden floats each.
  std::vector<float> h, c;
  // The map's way (rl.map_way): the episode's closed moves and the step each closed at, made by
  // the replay when it first fills a sequence of this episode.
  mutable std::vector<task::WayMap::Closure> way_closures;
  mutable bool way_mapped = false;

  int length() const { return static_cast<int>(steps.size()); }
  int previous_action(int t) const { return t == 0 ? first_previous_action : steps[static_cast<std::size_t>(t - 1)].action; }
};

}  // namespace hernav::rl
