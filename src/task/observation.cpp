#include "hernav/task/observation.hpp"

#include <algorithm>

namespace hernav::task {

int LatentTable::add_scene(int poses) {
  codes_.emplace_back(static_cast<std::size_t>(poses) * static_cast<std::size_t>(dim_), 0.0f);
  return static_cast<int>(codes_.size()) - 1;
}

void write_observation(const ObservationLayout& layout, const float* latent, const Eigen::Vector2f& position,
                       const Eigen::Vector2f& goal, int previous_action, float* out) {
  out = std::copy(latent, latent + layout.latent, out);
  if (layout.position) {
    *out++ = position.x();
    *out++ = position.y();
  }
  *out++ = goal.x();
  *out++ = goal.y();
  std::fill(out, out + layout.actions, 0.0f);
  if (previous_action >= 0 && previous_action < layout.actions) out[previous_action] = 1.0f;
}

}  // namespace hernav::task
