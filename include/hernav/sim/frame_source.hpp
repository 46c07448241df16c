// Camera frames of one scene by pose index: rendered live each time, or (the pose cache)
// rendered once per (cell, heading) and handed back as a view afterwards. The grid is discrete
// and the scene static, so a pose always shows the same frame.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "hernav/sim/renderer.hpp"
#include "hernav/sim/scene_world.hpp"

namespace hernav::sim {

class RenderThread;

struct FrameView {
  const std::uint8_t* rgb = nullptr;  // height rows of width*3 bytes, top row first
  const float* depth = nullptr;       // width*height metres, same layout; only with camera.depth
  int width = 0;
  int height = 0;
  std::size_t bytes() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3; }
};

class FrameSource {
 public:
  // The room as `appearance` makes it look (sim.randomize; scene_appearance for its own look).
  // With a `helper` (which must outlive the source), frames() and frames_into() draw half of
  // each batch on its display at the same time (with a renderer of its own, made on the first
  // batch).
  FrameSource(const GlContext& context, std::shared_ptr<const SceneWorld> world, const CameraConfig& camera,
              const Appearance& appearance, bool cache, RenderThread* helper = nullptr);
  ~FrameSource();
  FrameSource(const FrameSource&) = delete;
  FrameSource& operator=(const FrameSource&) = delete;

  // The frame at a pose; valid until the next call (live) or for the source's life (cached).
  FrameView frame(int pose);
  // The frames of several poses, all drawn before any is read back (Renderer::draw), so llvmpipe
  // rasterises one while the next is drawn, the later half on the helper's display where there
  // is one; the same pixels as frame() pose by pose. The views are valid until the next call
  // (live) or for the source's life (cached).
  std::vector<FrameView> frames(const std::vector<int>& poses);
  // The same frames written to the caller's buffers: rgb[i] (width*height*3 bytes) and, where
  // given and the camera has depth, depth[i]. Live, they are read straight there (no copy);
  // cached, copied from the cache.
  void frames_into(const std::vector<int>& poses, const std::vector<std::uint8_t*>& rgb,
                   const std::vector<float*>& depth);
  // Renders every pose not yet cached (no-op without the cache).
  void fill_cache();
  std::size_t cached_poses() const { return cached_; }
  int width() const { return renderer_.width(); }
  int height() const { return renderer_.height(); }
  bool has_helper() const { return helper_ != nullptr; }

 private:
  CameraPose camera(int pose) const;
  // Draws the poses at `rows` and reads each into rgb/depth[row]: the later half on the helper's
  // display at the same time, where there is one.
  void draw_and_read(const std::vector<int>& poses, std::vector<std::size_t> rows,
                     const std::vector<std::uint8_t*>& rgb, const std::vector<float*>& depth);
  // The same on one renderer, up to kInFlight at a time.
  void draw_and_read_on(Renderer& renderer, const std::vector<int>& poses, const std::vector<std::size_t>& rows,
                        const std::vector<std::uint8_t*>& rgb, const std::vector<float*>& depth) const;
  FrameView cached(int pose) const;  // the stored frame (with the cache, once rendered)

  std::shared_ptr<const SceneWorld> world_;
  Renderer renderer_;
  RenderThread* helper_;
  CameraConfig camera_;  // for the helper's renderer
  Appearance appearance_;
  std::unique_ptr<Renderer> helper_renderer_;  // on the helper's context; made and freed on its thread
  bool cache_;
  bool depth_;
  std::vector<std::uint8_t> live_;  // without the cache: one frame per pose last asked for
  std::vector<float> live_depth_;
  std::vector<std::vector<std::uint8_t>> frames_;  // per pose; empty until first rendered
  std::vector<std::vector<float>> depths_;         // per pose, with camera.depth
  std::size_t cached_ = 0;
};

}  // namespace hernav::sim
