// Pictures of cross-sections: OpenGL 3.3 core, offscreen and multisampled, read back to an
// Image. Shading as the paper's Section 5.2: Lambert's cosine law on the averaged vertex
// normals for brightness, the orientation angle's colour for hue, both Gouraud-interpolated;
// two-sided, so inner faces are lit too.
#pragma once

#include <memory>
#include <string>

#include <glm/vec3.hpp>

#include "render/egl_context.h"
#include "complex/complex.h"
#include "engine/hyperplane.h"
#include "engine/surface.h"
#include "render/image.h"

namespace hs {

// A view given by the user: azimuth and elevation in degrees, a distance (0: keep the framed
// one). The command line parses it from "AZ,EL[,DIST]".
struct CameraView {
  float azimuth = -35.0f, elevation = 30.0f, distance = 0.0f;
};

// Orbit camera around a target: azimuth and elevation in degrees, distance in scene units.
struct Camera {
  glm::vec3 target{0.0f};
  float azimuth = -35.0f, elevation = 30.0f, distance = 10.0f, fov_degrees = 30.0f;
  // Frames a bounding box (the section's coordinates can only lie in it), keeping the angles.
  void frame(const glm::vec3& lo, const glm::vec3& hi);
  // Frames the complex's projection onto H's basis: every section by a parallel hyperplane
  // lies in it.
  void frame_projection(const TetComplex& c, const Hyperplane& h);
  void frame_projection(const glm::vec4* position, std::size_t vertices, const Hyperplane& h);
  // Sets the angles (and the distance, when given: > 0), keeping the target.
  void set_view(const CameraView& view);
};

// The colour of self-intersection curves in pictures and the viewer (linear RGB): white, which
// no hue of the colour map is.
inline constexpr float kCrossingColour[3] = {1.0f, 1.0f, 1.0f};

// Draws a surface into the bound framebuffer of the current OpenGL 3.3 context (a headless
// one, or a window's). Precondition: a context is current for its whole life.
class SurfaceDrawer {
 public:
  SurfaceDrawer();
  ~SurfaceDrawer();
  SurfaceDrawer(const SurfaceDrawer&) = delete;
  SurfaceDrawer& operator=(const SurfaceDrawer&) = delete;
  // Clears and draws at viewport size width x height; `lines` (the section's
  // self-intersection curves, in its coordinates) over it in kCrossingColour, pulled a little
  // towards the eye so that the surfaces they lie on do not hide them.
  void draw(const Surface& s, const Camera& camera, int width, int height, bool wireframe = false,
            const Polylines* lines = nullptr);

 private:
  unsigned program_ = 0, vao_ = 0, vbo_ = 0, ebo_ = 0;
};

class Renderer {
 public:
  // Throws std::runtime_error for a size outside 1..8192 or when no headless GL is available.
  Renderer(int width, int height, int samples = 4);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image render(const Surface& s, const Camera& camera, bool wireframe = false, const Polylines* lines = nullptr);
  const std::string& gl_renderer() const { return gl_.renderer(); }
  const std::string& gl_version() const { return gl_.version(); }

 private:
  struct Gl;
  HeadlessGl gl_;
  std::unique_ptr<Gl> g_;
  std::unique_ptr<SurfaceDrawer> drawer_;
  int width_, height_;
};

}  // namespace hs
