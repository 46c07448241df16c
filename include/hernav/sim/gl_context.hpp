// A headless OpenGL context through EGL: a GPU via EGL_EXT_platform_device where one is
// present, else Mesa's surfaceless platform (llvmpipe on the CPU). Never needs a display.
#pragma once
#include <memory>
#include <string>

#include "hernav/sim/sim_config.hpp"

namespace hernav::sim {

class GlContext {
 public:
  // platform (sim.renderer): automatic (device, then surfaceless), device or surfaceless.
  explicit GlContext(EglPlatform platform = EglPlatform::automatic);
  // Mesa's software device through EGL_EXT_platform_device: llvmpipe on a display apart from the
  // surfaceless one, with rasteriser threads of its own (RenderThread). An Error where the
  // driver lists no software device.
  struct SoftwareDevice {};
  explicit GlContext(SoftwareDevice);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread.
  void make_current() const;
  // e.g. "surfaceless: llvmpipe (LLVM 15.0.6, 256 bits)"
  const std::string& description() const { return description_; }
  // The driver's GL_RENDERER and GL_VERSION: two contexts that give the same draw the same pixels.
  const std::string& renderer() const { return renderer_; }
  // Mesa's llvmpipe, on the CPU (RenderThread adds a second display only beside it).
  bool llvmpipe() const { return renderer_.rfind("llvmpipe", 0) == 0; }

 private:
  void create_context();  // on the display opened, made current on the calling thread

  struct Egl;
  std::unique_ptr<Egl> egl_;
  std::string description_;
  std::string renderer_;
};

}  // namespace hernav::sim
