// TetComplex: a 3-manifold as tetrahedra glued along their facets (docs/DESIGN.md, "The tet
// complex").
//
// Flat structure-of-arrays storage in the spirit of Geogram: vertex arrays indexed by vertex id,
// tetrahedron arrays with four entries per tetrahedron (label or facet i of tetrahedron t at
// 4t + i). Facet i is opposite vertex i; adj[4t+i] is the tetrahedron across it (-1 on a
// boundary facet); pmt[4t+i] maps the labels of t to the labels of that neighbour.
//
// This module (CMake target hyperslice_complex) is the data type every other part shares: it
// knows nothing of TetGen, of the meshing pipeline or of OpenCL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "complex/perm.h"

namespace hs {

struct TetComplex {
  // Vertex arrays.
  std::vector<glm::vec4> position;  // the point in R^4
  std::vector<glm::vec3> param;     // its point in P; empty when the complex has no P
  std::vector<glm::vec4> normal4;   // unit vertex 4-normal (complex/normals.h)
  bool exact_normals = false;       // normal4 are the immersion's exact normals, not averages

  // Tetrahedron arrays, four entries per tetrahedron.
  std::vector<std::int32_t> tet_vertices;
  std::vector<std::int32_t> adj;
  std::vector<Perm> pmt;
  // Bit e of owner_mask[t]: t owns its local edge e, the first tetrahedron of the edge's ring in
  // tetrahedron order (complex/device_form.h). Set by a loaded file (which stores them, found
  // from the rings when it was written), checked by validate() against the rings; empty
  // otherwise. Nothing else reads it: the writer and the engine find the owners afresh.
  std::vector<std::uint8_t> owner_mask;

  // Where the complex came from, e.g. "torus3 a=4 b=2 sites=6500 seed=1".
  std::string provenance;

  // A graph complex (x, y, z, K F) of a point field F over a mesh of R^3 (`hyperslice import
  // --field`): F's name and K, so that the isosurface F = f is the section by w = K f
  // (docs/DESIGN.md, "Imported meshes and isosurfaces"). An empty name: not a graph complex.
  std::string field_name;
  double field_scale = 1.0;

  std::int64_t num_vertices() const { return static_cast<std::int64_t>(position.size()); }
  std::int64_t num_tets() const { return static_cast<std::int64_t>(tet_vertices.size() / 4); }
  bool has_param() const { return !param.empty(); }
  bool is_graph() const { return !field_name.empty(); }

  std::int32_t vertex(std::int64_t t, int i) const { return tet_vertices[4 * t + i]; }
  std::int32_t neighbour(std::int64_t t, int i) const { return adj[4 * t + i]; }
  Perm gluing(std::int64_t t, int i) const { return pmt[4 * t + i]; }
};

}  // namespace hs
