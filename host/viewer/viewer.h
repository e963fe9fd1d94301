// The interactive viewer: a window in which the hyperplane is moved and turned in 4D and the
// section is sliced anew and redrawn every frame (the paper's aim of a highly interactive
// system), with a small Dear ImGui panel.
#pragma once

#include <optional>
#include <string>

#include <glm/vec4.hpp>

#include "complex/complex.h"
#include "complex/complex_file.h"
#include "engine/engine.h"
#include "render/renderer.h"

namespace hs {

struct ViewerOptions {
  glm::dvec4 normal{0, 0, 0, 1};
  double offset = 0.0;
  bool offset_given = false;
  std::optional<CameraView> camera;  // unset: framed
  int width = 1280, height = 720;
  Backend backend = Backend::Auto;
  int frames = 0;          // > 0: render this many frames, then exit
  std::string screenshot;  // written at exit when set (PNG)
  int samples = 0;         // multisampling of the window (llvmpipe: each sample costs frame rate)
  bool quiet = false;
  bool crossings = false;  // start with the self-intersection curves shown (key c toggles)
};

// Runs the viewer until the window closes (or `frames` have been drawn). Throws
// std::runtime_error with one line when there is no display ("use hyperslice render").
// Prints a frame-time summary on stderr at exit unless quiet.
void run_viewer(const ComplexFile& c, const ViewerOptions& o);

}  // namespace hs
