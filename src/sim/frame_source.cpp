#include "hernav/sim/frame_source.hpp"

namespace hernav::sim {

FrameSource::FrameSource(const GlContext& context, std::shared_ptr<const SceneWorld> world,
                         const CameraConfig& camera, bool cache)
    : world_(std::move(world)), renderer_(context, world_->scene, camera), cache_(cache) {
  const std::size_t bytes = static_cast<std::size_t>(renderer_.width()) * static_cast<std::size_t>(renderer_.height()) * 3;
  live_.resize(bytes);
  if (cache_) frames_.resize(static_cast<std::size_t>(world_->grid->pose_count()));
}

FrameView FrameSource::frame(int pose) {
  const auto& grid = *world_->grid;
  const CameraPose camera = camera_pose(grid.position(NavGrid::pose_cell(pose)), NavGrid::pose_heading(pose));
  if (!cache_) {
    renderer_.render(camera, live_.data());
    return {live_.data(), renderer_.width(), renderer_.height()};
  }
  auto& stored = frames_[static_cast<std::size_t>(pose)];
  if (stored.empty()) {
    stored.resize(live_.size());
    renderer_.render(camera, stored.data());
    ++cached_;
  }
  return {stored.data(), renderer_.width(), renderer_.height()};
}

void FrameSource::fill_cache() {
  if (!cache_) return;
  for (int pose = 0; pose < world_->grid->pose_count(); ++pose) frame(pose);
}

}  // namespace hernav::sim
