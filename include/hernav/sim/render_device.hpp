// Where frames are drawn: an OpenGL context (sim.renderer) and, on llvmpipe with
// sim.render_threads > 1, a second display on a thread of its own (RenderThread). An Env makes
// one on its first frame; envs that render one after another can share one instead
// (Env::use_render_device), so that Mesa compiles its shaders once rather than once per env:
// collect walks each room with an env of its own, and on a 2-core Zen 1 a device per room took
// half of its 64 s.
#pragma once
#include <memory>

#include "hernav/sim/gl_context.hpp"
#include "hernav/sim/render_thread.hpp"
#include "hernav/sim/sim_config.hpp"

namespace hernav::sim {

class RenderDevice {
 public:
  explicit RenderDevice(const SimConfig& config);
  RenderDevice(const RenderDevice&) = delete;
  RenderDevice& operator=(const RenderDevice&) = delete;

  const GlContext& context() const { return *context_; }
  RenderThread* helper() const { return helper_.get(); }  // null: one display only
  // The settings it was made for: an env with others cannot use it.
  EglPlatform platform() const { return platform_; }
  int render_threads() const { return render_threads_; }

 private:
  EglPlatform platform_;
  int render_threads_;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<RenderThread> helper_;  // goes before the context it was opened beside
};

}  // namespace hernav::sim
