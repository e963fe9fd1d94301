// The cross-section surface: an indexed, welded triangle mesh in H's 3D coordinates.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

namespace hs {

struct Surface {
  std::vector<glm::vec4> position;  // xyz in H's basis, w = 0; one vertex per crossed edge
  std::vector<glm::vec4> normal;    // unit shading normal in xyz, orientation angle (radians) in w
  std::vector<std::uint32_t> rgba;  // colour of the angle, 0xAABBGGRR
  std::vector<std::uint32_t> triangles;     // three vertex ids per triangle
  std::vector<std::int32_t> triangle_tet;   // the tetrahedron each triangle comes from
  std::vector<std::int32_t> active_tets;    // tetrahedra the hyperplane cuts, in order

  std::size_t num_vertices() const { return position.size(); }
  std::size_t num_triangles() const { return triangles.size() / 3; }
};

struct SurfaceTopology {
  std::int64_t vertices = 0, edges = 0, faces = 0;
  std::int64_t euler = 0;       // V - E + F
  std::int64_t components = 0;  // connected by shared vertices
  std::int64_t boundary_edges = 0;   // edges in exactly one triangle
  std::int64_t boundary_curves = 0;  // connected curves of boundary edges
  bool watertight = false;  // every edge in exactly two triangles (so false on any boundary)
  bool manifold = false;    // every edge in one or two triangles
  bool oriented = false;    // manifold, and no edge traversed twice in the same direction
  bool orientable = false;  // manifold, and its triangles can be rewound to be oriented (a Klein
                            // bottle cannot); a section of a non-orientable manifold may be either
};

// Counts, Euler characteristic, components, watertightness and orientation of a section.
// Throws std::logic_error when a triangle names a vertex the surface does not have (an engine
// bug, never an input's fault).
SurfaceTopology analyze(const Surface& s);

}  // namespace hs
