// TetComplex: a 3-manifold as tetrahedra glued along their facets (DESIGN.md, "The tet complex").
//
// Flat structure-of-arrays storage in the spirit of Geogram: vertex arrays indexed by vertex id,
// tetrahedron arrays with four entries per tetrahedron (label or facet i of tetrahedron t at
// 4t + i). Facet i is opposite vertex i; adj[4t+i] is the tetrahedron across it (-1 on a
// boundary facet); pmt[4t+i] maps the labels of t to the labels of that neighbour.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "perm.h"

namespace hs {

struct TetComplex {
  // Vertex arrays.
  std::vector<glm::vec4> position;  // the point in R^4
  std::vector<glm::vec3> param;     // its point in P; empty when the complex has no P
  std::vector<glm::vec4> normal4;   // unit vertex 4-normal (see compute_vertex_normals)

  // Tetrahedron arrays, four entries per tetrahedron.
  std::vector<std::int32_t> tet_vertices;
  std::vector<std::int32_t> adj;
  std::vector<Perm> pmt;

  // Where the complex came from, e.g. "torus3 a=4 b=2 sites=6500 seed=1".
  std::string provenance;

  std::int64_t num_vertices() const { return static_cast<std::int64_t>(position.size()); }
  std::int64_t num_tets() const { return static_cast<std::int64_t>(tet_vertices.size() / 4); }
  bool has_param() const { return !param.empty(); }

  std::int32_t vertex(std::int64_t t, int i) const { return tet_vertices[4 * t + i]; }
  std::int32_t neighbour(std::int64_t t, int i) const { return adj[4 * t + i]; }
  Perm gluing(std::int64_t t, int i) const { return pmt[4 * t + i]; }
};

// A cell-tuple (t, p0, p1, p2, p3): vertex p0, edge p0p1, facet p0p1p2 of tetrahedron t.
struct CellTuple {
  std::int32_t tet;
  Perm labels;  // labels[k] == p_k
  friend bool operator==(CellTuple a, CellTuple b) { return a.tet == b.tet && a.labels == b.labels; }
};

// The next tetrahedron around edge p0p1, across facet p0p1p2 (DESIGN.md's tnext, with the
// corrected order of the last two labels). Precondition: a.tet is valid and facet p3 of it is
// not a boundary facet; otherwise the result has tet == -1.
CellTuple tnext(const TetComplex& c, CellTuple a);

// Three point ids in increasing order: the name of a facet whatever its labels, and its hash.
struct FacetKey {
  std::int32_t a, b, c;
  bool operator==(const FacetKey& o) const { return a == o.a && b == o.b && c == o.c; }
};
struct FacetKeyHash {
  std::size_t operator()(const FacetKey& k) const;
};
FacetKey sorted_facet_key(std::int32_t a, std::int32_t b, std::int32_t c);

// For each facet 4t+i, the tetrahedron sharing the same three ids of `tet_points` (-1 if none).
// Throws std::runtime_error if three ids bound more than two tetrahedra or a tetrahedron
// repeats an id.
std::vector<std::int32_t> neighbours_by_points(const std::vector<std::int32_t>& tet_points);

// Fills adj and pmt for facets whose neighbour is given (neighbours[4t+i] >= 0): the labels
// are matched through `tet_points`, ids that are distinct within each tetrahedron and shared
// by glued facets (TetGen's point ids, or vertex ids for a simplicial complex). Facets with a
// negative neighbour become boundary facets (adj -1, pmt identity). Throws std::runtime_error
// if a neighbour does not share the facet's three ids.
void glue_by_points(TetComplex& c, const std::vector<std::int32_t>& tet_points,
                    const std::vector<std::int32_t>& neighbours);

// Glues facet fa of tetrahedron ta to facet fb of tetrahedron tb, label j of ta going to
// label s[j] of tb (s[fa] == fb); sets both directions. Throws if either facet is glued.
void glue_facets(TetComplex& c, std::int32_t ta, int fa, std::int32_t tb, int fb, Perm s);

// Orients a complex without P by breadth-first search over the gluings: each tetrahedron is
// kept or has labels 2 and 3 swapped so that every gluing permutation is odd, then the
// gluings are rebuilt from the vertex ids (so the complex must be simplicial). Throws
// std::runtime_error naming a tetrahedron when the complex is not orientable.
void orient_by_search(TetComplex& c);

// The 4-normal of a tetrahedron: the generalized cross product N of its edge vectors
// e1 = x1 - x0, e2 = x2 - x0, e3 = x3 - x0, with det(e1, e2, e3, N) > 0. |N| is six times the
// tetrahedron's 3-volume, so sums of these are volume-weighted.
glm::dvec4 tet_normal4(const glm::dvec4& x0, const glm::dvec4& x1, const glm::dvec4& x2,
                       const glm::dvec4& x3);

// normal4[v] = normalized sum of tet_normal4 over the tetrahedra incident to v.
void compute_vertex_normals(TetComplex& c);

// The device-resident form of the gluings: one word per facet, (neighbour << 5) | permutation
// index, HS_GLUE_BOUNDARY on a boundary facet (kernels/common/cell_tuple.h). Throws
// std::length_error beyond 2^27 tetrahedra.
std::vector<std::uint32_t> pack_gluings(const TetComplex& c);

// Bytes the engine keeps on the device per tetrahedron, vertices included: tet_vertices
// (int4) and packed gluings (uint4) per tetrahedron, position and normal4 (float4 each) per
// vertex.
double device_bytes_per_tet(const TetComplex& c);

}  // namespace hs
