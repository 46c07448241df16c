#include "hernav/sim/gl_context.hpp"

#define EGL_EGLEXT_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include <cstring>
#include <vector>

#include "hernav/core/error.hpp"
#include "hernav/core/log.hpp"

namespace hernav::sim {

struct GlContext::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

const char* kInstallHint =
    "install Mesa's EGL and drivers (Debian: libegl1 libegl-mesa0 libgl1-mesa-dri, or run scripts/install-deps.sh)";

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// Tries each EGL device in turn (GPUs first as the driver lists them); returns an initialised
// display. Mesa also lists its software renderer (llvmpipe) as a device: `software` picks it
// alone, else it is skipped, since the surfaceless platform covers it.
EGLDisplay open_device_display(std::string& description, bool software) {
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!query_devices || !get_display) return EGL_NO_DISPLAY;
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  query_devices(count, devices.data(), &count);
  for (EGLint i = 0; i < count; ++i) {
    const char* extensions = query_string ? query_string(devices[static_cast<std::size_t>(i)], EGL_EXTENSIONS) : nullptr;
    if (has_extension(extensions, "EGL_MESA_device_software") != software) continue;
    EGLDisplay display = get_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) {
      description = software ? "software device" : "device " + std::to_string(i);
      return display;
    }
  }
  return EGL_NO_DISPLAY;
}

EGLDisplay open_surfaceless_display(std::string& description) {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) return EGL_NO_DISPLAY;
  EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) return EGL_NO_DISPLAY;
  description = "surfaceless";
  return display;
}

}  // namespace

GlContext::GlContext(EglPlatform platform) : egl_(std::make_unique<Egl>()) {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_extensions) fail("EGL is not available: ", kInstallHint);
  if (platform != EglPlatform::surfaceless && has_extension(client_extensions, "EGL_EXT_platform_device"))
    egl_->display = open_device_display(description_, /*software=*/false);
  if (egl_->display == EGL_NO_DISPLAY && platform != EglPlatform::device &&
      has_extension(client_extensions, "EGL_MESA_platform_surfaceless"))
    egl_->display = open_surfaceless_display(description_);
  if (egl_->display == EGL_NO_DISPLAY)
    fail("no EGL display could be made (platform '", config::name_of(platform), "'): ", kInstallHint);
  create_context();
}

GlContext::GlContext(SoftwareDevice) : egl_(std::make_unique<Egl>()) {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client_extensions && has_extension(client_extensions, "EGL_EXT_platform_device"))
    egl_->display = open_device_display(description_, /*software=*/true);
  if (egl_->display == EGL_NO_DISPLAY) fail("EGL offers no software device (Mesa's EGL_MESA_device_software)");
  create_context();
}

void GlContext::create_context() {
  if (!eglBindAPI(EGL_OPENGL_API)) fail("EGL cannot bind desktop OpenGL: ", kInstallHint);
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(egl_->display, config_attributes, &config, 1, &configs) || configs < 1)
    fail("EGL offers no OpenGL config on ", description_, ": ", kInstallHint);
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  egl_->context = eglCreateContext(egl_->display, config, EGL_NO_CONTEXT, context_attributes);
  if (egl_->context == EGL_NO_CONTEXT) fail("EGL cannot create an OpenGL 3.3 core context on ", description_);
  make_current();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  renderer_ = std::string(renderer ? renderer : "unknown renderer") + ", OpenGL " + (version ? version : "?");
  description_ += std::string(": ") + (renderer ? renderer : "unknown renderer");
  log::debug("OpenGL context: ", description_);
}

GlContext::~GlContext() {
  if (egl_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    // The display is shared by every context of the process, so it is not terminated here.
    if (egl_->context != EGL_NO_CONTEXT) eglDestroyContext(egl_->display, egl_->context);
  }
}

void GlContext::make_current() const {
  if (!eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context))
    fail("EGL cannot make the OpenGL context current (needs EGL_KHR_surfaceless_context)");
}

}  // namespace hernav::sim
