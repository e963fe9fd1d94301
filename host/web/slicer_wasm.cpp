// The page's slicer (docs/DESIGN.md, "The page"): the engine's sequential path compiled to
// WebAssembly by emscripten: the same slicing program (engine/slice_program.h), the same
// per-processor steps (kernels/common) and the same section topology (engine/surface.h) as
// `hyperslice slice --backend serial`, so a section on the page is the one the command makes,
// bit for bit. The page hands it the complex's arrays (web/share_page.h describes them) and asks
// for sections; every result stays in this module's memory until the next call.
#include <emscripten/emscripten.h>

#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "common/colour.h"
#include "engine/engine.h"
#include "engine/engine_internal.h"
#include "engine/hyperplane.h"
#include "engine/resident.h"
#include "engine/surface.h"
#include "topology/selfcheck.h"
#include "topology/timeline.h"

namespace {

struct State {
  std::unique_ptr<hs::Engine> engine;
  std::shared_ptr<const hs::ResidentComplex> complex;
  hs::Surface section;
  hs::SurfaceTopology topology;
  std::string components;  // "2 x torus + sphere", as the timeline names a section
  std::string error;
  std::vector<float> basis;  // the last hyperplane's e1, e2, e3, n (16 floats)
  hs::DoublePointSurface double_points;  // of an immersed complex, else empty
  hs::CrossingCurves crossings;          // of the last section
};

State& state() {
  static State s;
  return s;
}

}  // namespace

extern "C" {

// Takes over the arrays (each allocated with malloc by the page, freed here): V vertices'
// positions and, with exact, their 4-normals (4 floats each); T tetrahedra's vertex ids and
// gluing words (4 each). Returns 0, or 1 with hs_web_error() naming the problem.
EMSCRIPTEN_KEEPALIVE int hs_web_load(std::int32_t V, std::int32_t T, float* position, float* normal4,
                                     std::int32_t* tets, std::uint32_t* glue, std::int32_t exact,
                                     std::int32_t non_orientable) {
  State& s = state();
  s.error.clear();
  try {
    hs::DeviceForm d;
    d.position.resize(static_cast<std::size_t>(V));
    d.vertex_normal4.resize(static_cast<std::size_t>(V));
    std::memcpy(d.position.data(), position, 16 * static_cast<std::size_t>(V));
    if (exact) std::memcpy(d.vertex_normal4.data(), normal4, 16 * static_cast<std::size_t>(V));
    d.exact_normals = exact != 0;
    d.tets.resize(static_cast<std::size_t>(T));
    std::memcpy(d.tets.data(), tets, 16 * static_cast<std::size_t>(T));
    d.glue.assign(glue, glue + 4 * static_cast<std::size_t>(T));
    hs::ResidentComplex r = hs::make_resident(std::move(d), hs::kScanBlock);
    r.non_orientable = non_orientable != 0;
    s.complex = std::make_shared<const hs::ResidentComplex>(std::move(r));
    hs::EngineOptions o{hs::Backend::Serial};
    s.engine = hs::make_serial_engine(o, s.complex, nullptr);
  } catch (const std::exception& e) {
    s.error = e.what();
  }
  std::free(position);
  std::free(normal4);
  std::free(tets);
  std::free(glue);
  return s.error.empty() ? 0 : 1;
}

// Takes over the double-point surface (malloc'd by the page, freed here): D vertices in R^4
// (4 floats each), F triangles (3 vertex ids each). Every later slice also cuts it by its
// hyperplane (topology/selfcheck.h: section_crossings). Returns 0, or 1 with hs_web_error().
EMSCRIPTEN_KEEPALIVE int hs_web_load_double_points(std::int32_t D, std::int32_t F, float* position, std::uint32_t* triangles) {
  State& s = state();
  s.error.clear();
  s.double_points = hs::DoublePointSurface{};
  s.double_points.position.resize(static_cast<std::size_t>(D));
  std::memcpy(s.double_points.position.data(), position, 16 * static_cast<std::size_t>(D));
  s.double_points.triangles.assign(triangles, triangles + 3 * static_cast<std::size_t>(F));
  for (const std::uint32_t v : s.double_points.triangles)
    if (v >= static_cast<std::uint32_t>(D)) s.error = "a double-point triangle names a vertex that is not there";
  if (!s.error.empty()) s.double_points = hs::DoublePointSurface{};
  std::free(position);
  std::free(triangles);
  return s.error.empty() ? 0 : 1;
}

// Slices by the hyperplane n.x = d (n need not be unit: Hyperplane::make normalises it, as the
// command does). Returns the triangle count, or -1 with hs_web_error().
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_slice(double nx, double ny, double nz, double nw, double d) {
  State& s = state();
  s.error.clear();
  if (!s.engine) {
    s.error = "no complex loaded";
    return -1;
  }
  try {
    const hs::Hyperplane h = hs::Hyperplane::make({nx, ny, nz, nw}, d);
    s.engine->slice(h, s.section);
    s.topology = hs::analyze(s.section);
    s.components = hs::section_shape(s.section).describe();  // as the timeline names it
    s.crossings = s.double_points.empty() ? hs::CrossingCurves{} : hs::section_crossings(s.double_points, h);
    s.basis.clear();
    for (const glm::vec4& v : {h.e1, h.e2, h.e3, h.normal})
      for (int k = 0; k < 4; ++k) s.basis.push_back(v[k]);
  } catch (const std::exception& e) {
    s.error = e.what();
    return -1;
  }
  return static_cast<std::int32_t>(s.section.num_triangles());
}

EMSCRIPTEN_KEEPALIVE const char* hs_web_error() { return state().error.c_str(); }
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_vertices() { return static_cast<std::int32_t>(state().section.num_vertices()); }
// xyzw per vertex (w = 0): the section in its hyperplane's basis.
EMSCRIPTEN_KEEPALIVE const float* hs_web_positions() { return &state().section.position.data()->x; }
// Unit shading normal xyz and the orientation angle in w, per vertex.
EMSCRIPTEN_KEEPALIVE const float* hs_web_normals() { return &state().section.normal.data()->x; }
EMSCRIPTEN_KEEPALIVE const std::uint32_t* hs_web_rgba() { return state().section.rgba.data(); }
EMSCRIPTEN_KEEPALIVE const std::uint32_t* hs_web_triangles() { return state().section.triangles.data(); }
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_active_tets() { return static_cast<std::int32_t>(state().section.active_tets.size()); }
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_euler() { return static_cast<std::int32_t>(state().topology.euler); }
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_components() { return static_cast<std::int32_t>(state().topology.components); }
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_watertight() { return state().topology.watertight ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_orientable() { return state().topology.orientable ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE const char* hs_web_named() { return state().components.c_str(); }
// The section's self-intersection curves: points (xyzw, w = 0, in the section's coordinates)
// and segments (two point ids each), and their count of connected curves.
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_crossing_points() { return static_cast<std::int32_t>(state().crossings.lines.points.size()); }
EMSCRIPTEN_KEEPALIVE const float* hs_web_crossing_point_data() { return &state().crossings.lines.points.data()->x; }
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_crossing_segments() { return static_cast<std::int32_t>(state().crossings.lines.num_segments()); }
EMSCRIPTEN_KEEPALIVE const std::uint32_t* hs_web_crossing_segment_data() { return state().crossings.lines.segments.data(); }
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_crossing_curves() { return static_cast<std::int32_t>(state().crossings.curves); }
EMSCRIPTEN_KEEPALIVE const float* hs_web_basis() { return state().basis.data(); }
EMSCRIPTEN_KEEPALIVE std::int32_t hs_web_folded() { return state().engine && state().engine->folded_hue() ? 1 : 0; }
// The colour of an orientation angle (radians), as the engine colours vertices: the colour bar.
EMSCRIPTEN_KEEPALIVE std::uint32_t hs_web_colour(float theta) { return hs_angle_rgba(theta); }

}  // extern "C"
