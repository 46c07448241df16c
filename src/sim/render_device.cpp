#include "hernav/sim/render_device.hpp"

namespace hernav::sim {

RenderDevice::RenderDevice(const SimConfig& config)
    : platform_(config.renderer),
      render_threads_(config.render_threads),
      context_(std::make_unique<GlContext>(config.renderer)) {
  if (config.render_threads > 1) helper_ = RenderThread::open_beside(*context_);
}

}  // namespace hernav::sim
