#include "hernav/sim/frame_source.hpp"

namespace hernav::sim {

FrameSource::FrameSource(const GlContext& context, std::shared_ptr<const SceneWorld> world,
                         const CameraConfig& camera, const Appearance& appearance, bool cache)
    : world_(std::move(world)),
      renderer_(context, world_->scene, camera, appearance),
      cache_(cache),
      depth_(camera.depth) {
  const std::size_t pixels = static_cast<std::size_t>(renderer_.width()) * static_cast<std::size_t>(renderer_.height());
  live_.resize(pixels * 3);
  if (depth_) live_depth_.resize(pixels);
  if (cache_) frames_.resize(static_cast<std::size_t>(world_->grid->pose_count()));
  if (cache_ && depth_) depths_.resize(frames_.size());
}

FrameView FrameSource::frame(int pose) {
  const auto& grid = *world_->grid;
  const CameraPose camera = camera_pose(grid.position(NavGrid::pose_cell(pose)), NavGrid::pose_heading(pose));
  if (!cache_) {
    renderer_.render(camera, live_.data(), depth_ ? live_depth_.data() : nullptr);
    return {live_.data(), depth_ ? live_depth_.data() : nullptr, renderer_.width(), renderer_.height()};
  }
  auto& stored = frames_[static_cast<std::size_t>(pose)];
  float* depth = nullptr;
  if (depth_) {
    auto& stored_depth = depths_[static_cast<std::size_t>(pose)];
    if (stored.empty()) stored_depth.resize(live_depth_.size());
    depth = stored_depth.data();
  }
  if (stored.empty()) {
    stored.resize(live_.size());
    renderer_.render(camera, stored.data(), depth);
    ++cached_;
  }
  return {stored.data(), depth, renderer_.width(), renderer_.height()};
}

void FrameSource::fill_cache() {
  if (!cache_) return;
  for (int pose = 0; pose < world_->grid->pose_count(); ++pose) frame(pose);
}

}  // namespace hernav::sim
