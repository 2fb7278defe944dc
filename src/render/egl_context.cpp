#include "render/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <fmt/format.h>

#include "core/error.h"

namespace tandem {

namespace {

/// The message of a failed EGL call, with what to install.
UserError egl_failure(const std::string& what) {
  return UserError(
      fmt::format("cannot render: {} (EGL error 0x{:x}); headless rendering needs Mesa's EGL "
                  "(Debian: libegl1 libegl-mesa0 libgl1-mesa-dri, see scripts/setup.sh)",
                  what, static_cast<unsigned>(eglGetError())));
}

}  // namespace

EglContext::EglContext() {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const std::string ext = client_ext ? client_ext : "";
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (ext.find("EGL_MESA_platform_surfaceless") == std::string::npos || get_platform_display == nullptr)
    throw egl_failure("EGL offers no Mesa surfaceless platform (EGL_MESA_platform_surfaceless)");
  EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor))
    throw egl_failure("eglInitialize failed on the surfaceless platform");
  // Surfaceless: no window; MuJoCo renders into its own framebuffer objects. Configs there carry the pbuffer bit.
  // clang-format off
  const EGLint attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                               EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                               EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_NONE};
  // clang-format on
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, attributes, &config, 1, &count) || count < 1) {
    eglTerminate(display);
    throw egl_failure("no EGL config with 8-bit RGBA, a 24-bit depth and an 8-bit stencil buffer for OpenGL");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    throw egl_failure("eglBindAPI(EGL_OPENGL_API) failed");
  }
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    throw egl_failure("eglCreateContext failed");
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    eglTerminate(display);
    throw egl_failure("eglMakeCurrent without a surface failed");
  }
  display_ = display;
  context_ = context;
  const char* vendor = eglQueryString(display, EGL_VENDOR);
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  description_ = fmt::format("EGL {}.{}, {}: {}", major, minor, vendor ? vendor : "?", renderer ? renderer : "?");
}

EglContext::~EglContext() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglReleaseThread();
  // The display stays initialised (initialising it again is allowed and cheap): eglTerminate would unload Mesa's
  // driver and leave its process-lifetime allocations unreachable, which LeakSanitizer reports as leaks.
}

}  // namespace tandem
