// Pieces the two paths and their programs share.
#pragma once

#include <memory>

#include "common/slice.h"
#include "engine/engine.h"
#include "engine/hyperplane.h"
#include "engine/live_blocks.h"
#include "engine/resident.h"

namespace hs {

// Tetrahedra per block of the enumeration scan (one virtual processor of classify_count and
// compact handles one block, in order, so slots come out in tetrahedron order).
constexpr hs_uint kScanBlock = HS_SCAN_BLOCK;
inline hs_uint scan_blocks(hs_uint tets) { return (tets + kScanBlock - 1) / kScanBlock; }
// Sub-blocks of HS_SUB_BLOCK tetrahedra (the classification's cut masks and height ranges).
inline hs_uint sub_blocks(hs_uint tets) { return (tets + HS_SUB_BLOCK - 1) / HS_SUB_BLOCK; }

// Whether a slice classifies its live blocks from side values computed on the spot (a small
// live set) rather than after a pass over every vertex (vertex_side): the pass streams V
// positions, the spot values cost four position gathers and dot products per live
// tetrahedron, measured here at about eight times a streamed vertex each (800k-site torus3:
// 8.2 ms against 0.6 + 2.9 ms at w = 2.9, 0.3 ms saved at w = 6.6). Either gives the same bits.
inline bool classify_on_the_spot(std::size_t live_tets, std::size_t vertices) { return 8 * live_tets < vertices; }

// Where a slice's side values come from: the heights n.x the engine keeps for a repeated normal
// (s = h - d), else the positions on the spot for a small live set, else the pass over every
// vertex. All three give the same bits.
struct SidePlan {
  bool heights = false, at_positions = false, vertex_pass = false;
};
inline SidePlan plan_sides(bool repeated_normal, std::size_t live_tets, std::size_t vertices) {
  SidePlan p;
  p.heights = repeated_normal;
  p.at_positions = !p.heights && classify_on_the_spot(live_tets, vertices);
  p.vertex_pass = !p.heights && !p.at_positions;
  return p;
}

// The normal whose heights an engine holds (none until a normal repeats).
struct KeptHeights {
  hs_float4 n{0, 0, 0, 0};
  bool valid = false;
  bool hold(hs_float4 normal) const { return valid && n == normal; }
};

inline hs_plane to_plane(const Hyperplane& h) {
  hs_plane p;
  p.n = h.normal;
  p.e1 = h.e1;
  p.e2 = h.e2;
  p.e3 = h.e3;
  p.d = h.offset;
  p.flip = h.left_handed ? 1u : 0u;
  p.axes = (h.e1 == glm::vec4(1, 0, 0, 0) && h.e2 == glm::vec4(0, 1, 0, 0) && h.e3 == glm::vec4(0, 0, 1, 0)) ? 1u : 0u;
  return p;
}

// The router's mode bits (kernels/common/shade.h): the hue mode (Auto resolved: Vertex where
// the vertex 4-normals are exact), folding on non-orientable complexes, exact shading.
inline hs_uint hue_bits(const ResidentComplex& r, HueMode mode) {
  if (mode == HueMode::Auto) mode = r.exact_normals ? HueMode::Vertex : HueMode::Routed;
  return (mode == HueMode::Vertex ? HS_HUE_VERTEX : HS_HUE_ROUTED) | (r.non_orientable ? HS_HUE_FOLD : 0u) |
         (r.exact_normals ? HS_SHADE_EXACT : 0u);
}

// Link codes (kernels/common/lower_link.h) on the host, with scratch for the largest link: every
// vertex on the sequential path, the vertices too large for a work-item on the OpenCL path.
// code[k] is written for vertex vertices[k], or for vertex k when vertices is null.
void host_vertex_links(const VertexStar& star, const hs_int4* tets, const hs_uint* glue, const float* height,
                       const hs_uint* vertices, std::size_t count, hs_uint* code);

// The backends over one host-resident complex made by make_resident(..., kScanBlock), culling
// with `blocks` (shared by Backend::Auto's two paths, so a slice is culled once) or their own.
std::unique_ptr<Engine> make_serial_engine(const EngineOptions& o, std::shared_ptr<const ResidentComplex> r,
                                           std::shared_ptr<LiveBlocks> blocks = nullptr);
std::unique_ptr<Engine> make_opencl_engine(const EngineOptions& o, std::shared_ptr<const ResidentComplex> r,
                                           std::shared_ptr<LiveBlocks> blocks = nullptr);
std::unique_ptr<Engine> make_auto_engine(const EngineOptions& o, std::shared_ptr<const ResidentComplex> r);

// Backend::Auto slices on the sequential path when the live blocks hold fewer tetrahedra
// than this, else on the OpenCL path. Measured on the 800,000-site torus3 (2-core EPYC, PoCL
// 3.1, medians of 30): w = 6.9 (1,940 cut, 13,000 live) sequential 0.21 ms against 0.40;
// w = 6.6 (7,561 cut, 54,784 live) 1.29-1.37 against 1.67-1.88; w = 6.2 (15,217 cut, above
// the threshold) 3.9 against 2.7-3.0: below it the OpenCL path's fixed cost of its enqueues
// and synchronization outweighs its second thread.
constexpr std::size_t kAutoSerialBelow = 65536;

}  // namespace hs
