#include "render/egl_context.h"

#include <stdexcept>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>

namespace hs {

namespace {

EGLDisplay open_display() {
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) return EGL_NO_DISPLAY;
  EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) return d;
  // A GPU's EGL: the first device.
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  if (!query_devices) return EGL_NO_DISPLAY;
  EGLDeviceEXT devices[8];
  EGLint n = 0;
  if (!query_devices(8, devices, &n)) return EGL_NO_DISPLAY;
  for (EGLint i = 0; i < n; ++i) {
    d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) return d;
  }
  return EGL_NO_DISPLAY;
}

}  // namespace

HeadlessGl::HeadlessGl() {
  EGLDisplay d = open_display();
  if (d == EGL_NO_DISPLAY)
    throw std::runtime_error("no EGL display for headless OpenGL (install libegl-mesa0 and libgl1-mesa-dri)");
  display_ = d;
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(d, config_attribs, &config, 1, &count) || count == 0 || !eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(d);
    throw std::runtime_error("EGL has no OpenGL configuration for headless rendering");
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(d, config, EGL_NO_CONTEXT, context_attribs);
  if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    if (ctx != EGL_NO_CONTEXT) eglDestroyContext(d, ctx);
    eglTerminate(d);
    throw std::runtime_error("EGL could not make an OpenGL 3.3 core context current without a surface");
  }
  context_ = ctx;
  const GLubyte* r = glGetString(GL_RENDERER);
  renderer_ = r ? reinterpret_cast<const char*>(r) : "unknown";
  const GLubyte* v = glGetString(GL_VERSION);
  version_ = v ? reinterpret_cast<const char*>(v) : "unknown";
}

HeadlessGl::~HeadlessGl() {
  EGLDisplay d = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(d, static_cast<EGLContext>(context_));
  eglTerminate(d);
}

}  // namespace hs
