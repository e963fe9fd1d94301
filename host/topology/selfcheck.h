// The self-check (docs/DESIGN.md, "Self-intersections"): whether the complex is embedded or
// immersed, the double-point surface where its image crosses itself, and what that surface
// leaves in a section (the curves along which the section's image crosses itself); and the
// places where two components of a section pass close without crossing (the paper's second
// concern near self-intersections).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "complex/complex.h"
#include "engine/engine.h"
#include "engine/hyperplane.h"
#include "engine/surface.h"

namespace hs {

// The double-point surface in R^4: the polygons of the pairs that meet, fanned into triangles
// and welded by their vertices' keys (exactly, not by distance).
struct DoublePointSurface {
  std::vector<glm::vec4> position;             // R^4
  std::vector<std::uint32_t> triangles;        // three vertex ids each
  std::vector<std::int32_t> triangle_pair;     // the pair (index into SelfCheck::pairs) of each

  std::size_t num_triangles() const { return triangles.size() / 3; }
  bool empty() const { return triangles.empty(); }
};

struct SelfCheck {
  std::size_t tets = 0;
  std::size_t candidates = 0;                             // pairs tested exactly
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;  // the tetrahedra that meet, (a, b) order
  DoublePointSurface surface;
  SurfaceTopology topology;                     // of the double-point surface
  std::vector<ComponentTopology> components;    // its components, as analyze_components
  double area = 0.0;                            // of the double-point surface
  std::size_t index_bytes = 0;
  double index_ms = 0.0, search_ms = 0.0, weld_ms = 0.0;
  std::string backend;

  bool embedded() const { return pairs.empty(); }
};

// What a self-check of a complex would cost, estimated before it runs: the pairs of
// tetrahedra whose boxes in R^4 overlap (the candidates the exact test would see, counted for
// a fixed sample of 256 tetrahedra against all and scaled), and the bytes of the polygons if
// every candidate met (each about kSelfCheckBytesPerPair).
struct SelfCheckEstimate {
  double candidate_pairs = 0.0;
  double bytes = 0.0;
  std::int64_t degenerate = 0;  // tetrahedra whose image has no 3-volume (corners affinely dependent)
};
inline constexpr double kSelfCheckBytesPerPair = 400.0;
// The default bound on candidate pairs: about 10 s here. Most box pairs end at the hyperplane
// and section tests before the exact one: 13.7 million of the spun figure-8 torus at 40,000
// sites took 2.3 s (kSelfCheckSecondsPerPair).
inline constexpr double kSelfCheckMaxPairs = 5e7;
inline constexpr double kSelfCheckSecondsPerPair = 2e-7;
SelfCheckEstimate estimate_selfcheck(const TetComplex& c);

// Refuses (std::invalid_argument, with the figures) a complex the self-check cannot answer
// for: a tetrahedron with a degenerate image (the all-zero complex would be called
// "embedded": nothing meets where nothing has volume), more than `max_pairs` estimated
// candidate pairs (a dense immersion: quadratic work), or polygons beyond the memory this
// machine has. Returns the estimate.
SelfCheckEstimate check_selfcheck_input(const TetComplex& c, double max_pairs = kSelfCheckMaxPairs);

// Runs the double-point search on the engine's path and welds the surface. Never throws for a
// complex the engine holds; an empty complex is embedded.
SelfCheck run_selfcheck(Engine& engine);

// The curves along which a section's image crosses itself: the double-point surface cut by H,
// in H's coordinates (w = 0) like the section, welded where the cut crosses an edge of the
// double-point surface.
struct CrossingCurves {
  Polylines lines;
  std::size_t curves = 0;                 // connected polylines
  std::size_t closed = 0;                 // of which closed (every point on two segments)
  double length = 0.0;                    // total, in H's units
  std::vector<double> curve_length;       // per curve, longest first
  std::vector<bool> curve_closed;         // per curve, in that order
};

// Cuts the double-point surface by H; the side of a vertex is n.x - d >= 0, as the slices take
// it. An empty surface gives no curves.
CrossingCurves section_crossings(const DoublePointSurface& surface, const Hyperplane& h);

// A place where two different components of a section pass within `factor` times the local
// mesh size of each other (the mean length of the edges at the two vertices), without the
// section crossing itself there.
struct NearMiss {
  glm::vec4 position{0.0f};  // midway between the two closest vertices, in H's coordinates
  double distance = 0.0;
  double mesh_size = 0.0;
  std::int64_t component_a = -1, component_b = -1;  // in analyze_components' order
};

// The default multiple of the local mesh size below which two components are a near miss: two
// edge lengths, closer than the mesh can separate sheets without their triangles touching.
inline constexpr double kNearMissFactor = 2.0;

// The near misses of a section: vertex pairs of different components closer than `factor`
// times the local mesh size, one per pair of components and cluster (pairs within a mesh size of
// a reported one are the same place). `crossings` removes the places where the components in
// fact cross (within a mesh size of a crossing curve). Preconditions: factor > 0.
std::vector<NearMiss> find_near_misses(const Surface& section, double factor, const CrossingCurves* crossings = nullptr);

}  // namespace hs
