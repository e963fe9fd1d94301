// Pictures of sections as the render command, the demo and the viewer's screenshots make them:
// one camera framing a whole sweep, a two-line caption, the colour bar.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "complex/complex.h"
#include "engine/engine.h"
#include "render/image.h"
#include "render/renderer.h"

namespace hs {

// One camera for a whole sweep: it frames the union of the sections' bounding boxes (a first
// pass of slices, which also warms the engine up), or the complex's projection onto H's basis
// when every section is empty.
Camera framed_camera(const TetComplex& c, Engine& engine, const glm::dvec4& normal, const std::vector<double>& offsets);

// Two lines: the hyperplane (with an optional title before it), then what the section holds.
std::vector<std::string> section_caption(const glm::dvec4& normal, double offset, const Surface& s,
                                         const SurfaceTopology& top, std::int64_t tets, const std::string& title = "");

// The render, the caption along the bottom, and the colour bar when `bar` (of the folded angle
// when `folded`: a non-orientable manifold, Engine::folded_hue).
Image section_picture(Renderer& r, const Surface& s, const Camera& cam, const std::vector<std::string>& caption,
                      bool bar, bool wireframe, bool folded = false, const Polylines* crossings = nullptr);

// The caption line that says the hue is the folded angle.
inline const char* kFoldedCaption = "NON-ORIENTABLE: HUE IS THE FOLDED ANGLE MIN(THETA, PI - THETA)";

// x with `digits` digits after the point, as captions and tables print numbers.
std::string format_fixed(double x, int digits = 2);


}  // namespace hs
