#include "hernav/sim/frame_source.hpp"

#include <algorithm>
#include <numeric>

#include "hernav/core/error.hpp"
#include "hernav/sim/render_thread.hpp"

namespace hernav::sim {
namespace {
constexpr std::size_t kInFlight = 16;
}  // namespace

FrameSource::FrameSource(const GlContext& context, std::shared_ptr<const SceneWorld> world,
                         const CameraConfig& camera, const Appearance& appearance, bool cache, RenderThread* helper)
    : world_(std::move(world)),
      renderer_(context, world_->scene, camera, appearance),
      helper_(helper),
      camera_(camera),
      appearance_(appearance),
      cache_(cache),
      depth_(camera.depth) {
  if (cache_) frames_.resize(static_cast<std::size_t>(world_->grid->pose_count()));
  if (cache_ && depth_) depths_.resize(frames_.size());
}

FrameSource::~FrameSource() {
  if (helper_renderer_) helper_->run([this] { helper_renderer_.reset(); });
}

CameraPose FrameSource::camera(int pose) const {
  const auto& grid = *world_->grid;
  return camera_pose(grid.position(NavGrid::pose_cell(pose)), NavGrid::pose_heading(pose));
}

FrameView FrameSource::cached(int pose) const {
  const auto p = static_cast<std::size_t>(pose);
  return {frames_[p].data(), depth_ ? depths_[p].data() : nullptr, renderer_.width(), renderer_.height()};
}

FrameView FrameSource::frame(int pose) {
  if (cache_ && !frames_[static_cast<std::size_t>(pose)].empty()) return cached(pose);  // no allocation
  return frames({pose})[0];
}

std::vector<FrameView> FrameSource::frames(const std::vector<int>& poses) {
  const std::size_t pixels = static_cast<std::size_t>(renderer_.width()) * static_cast<std::size_t>(renderer_.height());
  std::vector<std::uint8_t*> rgb(poses.size(), nullptr);  // where each pose drawn now is read to
  std::vector<float*> depth(poses.size(), nullptr);
  if (!cache_) {
    if (live_.size() < poses.size() * pixels * 3) live_.resize(poses.size() * pixels * 3);
    if (depth_ && live_depth_.size() < poses.size() * pixels) live_depth_.resize(poses.size() * pixels);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      rgb[i] = live_.data() + i * pixels * 3;
      if (depth_) depth[i] = live_depth_.data() + i * pixels;
    }
  } else {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      auto& stored = frames_[static_cast<std::size_t>(poses[i])];
      if (!stored.empty()) continue;  // cached before, or earlier in this batch
      stored.resize(pixels * 3);
      rgb[i] = stored.data();
      if (depth_) {
        auto& stored_depth = depths_[static_cast<std::size_t>(poses[i])];
        stored_depth.resize(pixels);
        depth[i] = stored_depth.data();
      }
      ++cached_;
    }
  }
  std::vector<std::size_t> rows;  // the poses to draw now
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (rgb[i]) rows.push_back(i);
  draw_and_read(poses, rows, rgb, depth);
  std::vector<FrameView> views(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    views[i] = cache_ ? cached(poses[i]) : FrameView{rgb[i], depth[i], renderer_.width(), renderer_.height()};
  }
  return views;
}

void FrameSource::frames_into(const std::vector<int>& poses, const std::vector<std::uint8_t*>& rgb,
                              const std::vector<float*>& depth) {
  if (rgb.size() != poses.size() || depth.size() != poses.size())
    fail("frames_into: ", poses.size(), " poses but ", rgb.size(), " colour and ", depth.size(), " depth buffers");
  for (std::size_t i = 0; i < rgb.size(); ++i)
    if (!rgb[i]) fail("frames_into: no colour buffer for pose ", poses[i]);
  if (cache_) {
    const std::vector<FrameView> views = frames(poses);
    const std::size_t pixels = static_cast<std::size_t>(width()) * static_cast<std::size_t>(height());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      std::copy_n(views[i].rgb, pixels * 3, rgb[i]);
      if (depth[i] && views[i].depth) std::copy_n(views[i].depth, pixels, depth[i]);
    }
    return;
  }
  std::vector<std::size_t> rows(poses.size());
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  std::vector<float*> wanted_depth = depth;
  if (!depth_) std::fill(wanted_depth.begin(), wanted_depth.end(), nullptr);
  draw_and_read(poses, rows, rgb, wanted_depth);
}

void FrameSource::draw_and_read(const std::vector<int>& poses, std::vector<std::size_t> rows,
                                const std::vector<std::uint8_t*>& rgb, const std::vector<float*>& depth) {
  if (helper_ && rows.size() >= 2) {
    if (!helper_renderer_)
      helper_->run([&] { helper_renderer_ = std::make_unique<Renderer>(helper_->context(), world_->scene, camera_, appearance_); });
    // The later half on the helper's display, at the same time; its job reads these locals, so
    // it is waited for before they go, whatever this thread's half throws.
    const std::vector<std::size_t> later(rows.begin() + static_cast<std::ptrdiff_t>(rows.size() / 2), rows.end());
    rows.resize(rows.size() / 2);
    helper_->start([&] { draw_and_read_on(*helper_renderer_, poses, later, rgb, depth); });
    try {
      draw_and_read_on(renderer_, poses, rows, rgb, depth);
    } catch (...) {
      try {
        helper_->wait();
      } catch (...) {
      }
      throw;
    }
    helper_->wait();
  } else {
    draw_and_read_on(renderer_, poses, rows, rgb, depth);
  }
}

void FrameSource::draw_and_read_on(Renderer& renderer, const std::vector<int>& poses, const std::vector<std::size_t>& rows,
                                   const std::vector<std::uint8_t*>& rgb, const std::vector<float*>& depth) const {
  // At most kInFlight framebuffers (0.5 MB each at 256²): more gain nothing on two cores.
  for (std::size_t first = 0; first < rows.size(); first += kInFlight) {
    const std::size_t count = std::min(kInFlight, rows.size() - first);
    for (std::size_t slot = 0; slot < count; ++slot)
      renderer.draw(camera(poses[rows[first + slot]]), static_cast<int>(slot));
    for (std::size_t slot = 0; slot < count; ++slot)
      renderer.read(static_cast<int>(slot), rgb[rows[first + slot]], depth[rows[first + slot]]);
  }
}

void FrameSource::fill_cache() {
  if (!cache_) return;
  std::vector<int> poses(static_cast<std::size_t>(world_->grid->pose_count()));
  for (std::size_t pose = 0; pose < poses.size(); ++pose) poses[pose] = static_cast<int>(pose);
  frames(poses);
}

}  // namespace hernav::sim
