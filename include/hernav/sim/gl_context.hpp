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
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread.
  void make_current() const;
  // e.g. "surfaceless: llvmpipe (LLVM 15.0.6, 256 bits)"
  const std::string& description() const { return description_; }

 private:
  struct Egl;
  std::unique_ptr<Egl> egl_;
  std::string description_;
};

}  // namespace hernav::sim
