// The complex as the engine keeps it resident (docs/DESIGN.md, "Virtual processors": the SoA
// parallel variables), the same arrays for the sequential path and the OpenCL path. Device
// packing lives here, with the engine, not with the complex.
#pragma once

#include <cstdint>
#include <vector>

#include "common/portable.h"
#include "complex/complex.h"

namespace hs {

struct ResidentComplex {
  std::vector<hs_float4> position;        // R^4, per vertex
  std::vector<hs_float4> vertex_normal4;  // unit, per vertex (the paper's hue mode)
  std::vector<hs_int4> tets;              // vertex ids, per tetrahedron
  std::vector<hs_uint> glue;              // packed gluing words, four per tetrahedron
  std::vector<hs_uchar> owner_mask;       // bit e: this tetrahedron owns its local edge e
  std::vector<hs_float4> block_box;       // lo, hi of each scan block's vertices (culling)
  std::vector<hs_float4> sub_box;         // the same per HS_SUB_BLOCK tetrahedra (classification)
  // The routing addresses (docs/DESIGN.md, "Message routing"): every edge's ring as tnext walks
  // it from the edge's owner, found once here. Edges are numbered in owner order (tetrahedron,
  // then local edge); the edges tetrahedron t owns are edge_base[t], edge_base[t] + 1, ...;
  // edge g's ring is ring_member[ring_begin[g] .. ring_begin[g + 1]), each member
  // hs_ring_member(tet, local edge, reversed) (kernels/common/slice.h), the owner first and the
  // last marked HS_RING_LAST. Every (tetrahedron, local edge) is a member of one ring, so
  // ring_member holds 6 T words, then HS_RING_PAD spare ones (the router's prefetch reads that
  // many members of any ring).
  std::vector<hs_uint> edge_base;         // per tetrahedron
  std::vector<hs_uint> ring_begin;        // per edge, and one past the last
  std::vector<hs_uint> ring_member;       // 6 T + HS_RING_PAD
  bool non_orientable = false;            // some gluing is even (validate: then not orientable)

  std::uint32_t num_vertices() const { return static_cast<std::uint32_t>(position.size()); }
  std::uint32_t num_tets() const { return static_cast<std::uint32_t>(tets.size()); }
};

// Flattens a complex for the engine. Edge owners are found by walking every edge ring with
// tnext once: the owner is the ring's first (tetrahedron, local edge) in tetrahedron order,
// and the walks are kept as the routing addresses. Throws std::invalid_argument for a complex
// that fails check_structure (complex/validate.h, naming the first problem) or has no vertex
// 4-normals, std::length_error beyond 2^27 tetrahedra. Complexes with boundary are fine: the
// rings of boundary edges are paths, walked end to end (kernels/common/ring.h).
// Blocks are `block` consecutive tetrahedra.
ResidentComplex make_resident(const TetComplex& c, hs_uint block);

// The vertex star: the tetrahedra around each vertex, as corners 4t + label (the label of the
// vertex in t), those of vertex v at corner[begin[v] .. begin[v + 1]) in increasing order. The
// lower links of the timeline walk it (kernels/common/lower_link.h); 4 bytes per corner, so 16
// per tetrahedron, built by a counting sort on the first query and then kept resident.
struct VertexStar {
  std::vector<hs_uint> begin;   // V + 1
  std::vector<hs_uint> corner;  // 4 T
  hs_uint max_link = 0;         // a bound on any link's vertex count: the largest star + 2
};
VertexStar make_vertex_star(const std::vector<hs_int4>& tets, hs_uint num_vertices);

// The device-resident form of the gluings: one word per facet, (neighbour << 5) | permutation
// index, HS_GLUE_BOUNDARY on a boundary facet (kernels/common/tnext.h). Throws
// std::length_error beyond 2^27 tetrahedra.
std::vector<std::uint32_t> pack_gluings(const TetComplex& c);

// Bytes the engine keeps on the device per tetrahedron, vertices included: tet_vertices
// (int4), packed gluings (uint4), the edge base and six ring members per tetrahedron, the ring
// bounds (counted as one per tetrahedron), position and normal4 (float4 each) per vertex.
double device_bytes_per_tet(const TetComplex& c);

}  // namespace hs
