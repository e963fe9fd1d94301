// A headless OpenGL 3.3 core context through EGL: Mesa's surfaceless platform (llvmpipe on a
// machine without a GPU), else an EGL device (a GPU's driver). No X server, no window.
#pragma once

#include <string>

namespace hs {

class HeadlessGl {
 public:
  // Throws std::runtime_error with one line when no EGL display or GL 3.3 context can be had.
  HeadlessGl();
  ~HeadlessGl();
  HeadlessGl(const HeadlessGl&) = delete;
  HeadlessGl& operator=(const HeadlessGl&) = delete;
  const std::string& renderer() const { return renderer_; }  // GL_RENDERER
  const std::string& version() const { return version_; }    // GL_VERSION

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string renderer_, version_;
};

}  // namespace hs
