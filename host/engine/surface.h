// The cross-section surface: an indexed, welded triangle mesh in H's 3D coordinates.
#pragma once

#include <cstdint>
#include <string>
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
  // Only with EngineOptions::vertex_owners, else empty: per vertex, the edge it lies on as its
  // owner names it, slot << 3 | local edge, where active_tets[slot] is the owner tetrahedron.
  std::vector<std::uint32_t> vertex_owner;

  std::size_t num_vertices() const { return position.size(); }
  std::size_t num_triangles() const { return triangles.size() / 3; }
};

// Line segments that go with a section (the curves along which its image crosses itself), in
// H's coordinates like it; the writers append their points after the surface's vertices.
struct Polylines {
  std::vector<glm::vec4> points;          // xyz in H's basis, w = 0
  std::vector<std::uint32_t> segments;    // two point ids each

  std::size_t num_segments() const { return segments.size() / 2; }
  bool empty() const { return segments.empty(); }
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

// One connected component of a section, as an abstract surface: by the classification of
// surfaces it is determined by orientability, genus and the number of boundary curves.
struct ComponentTopology {
  std::int64_t vertices = 0, edges = 0, faces = 0;
  std::int64_t euler = 0;
  std::int64_t boundary_curves = 0;
  bool manifold = true;     // every edge in one or two triangles
  bool orientable = true;
  // Orientable: the genus, (2 - euler - boundary_curves) / 2. Non-orientable: the number of
  // cross-caps, 2 - euler - boundary_curves. Meaningless (0) where not manifold.
  std::int64_t genus = 0;

  // "sphere", "torus", "genus-3 surface", "disc", "annulus", "Klein bottle", "projective
  // plane", "Moebius band", ...; "non-manifold" where an edge has three or more triangles.
  std::string name() const;
  // Same surface (the counts of vertices, edges and faces aside).
  bool same_surface(const ComponentTopology& o) const {
    return euler == o.euler && boundary_curves == o.boundary_curves && manifold == o.manifold &&
           orientable == o.orientable && genus == o.genus;
  }
};

// The components of a section (vertices that no triangle uses are left out), in the order of
// their smallest vertex. Throws std::logic_error as analyze does.
std::vector<ComponentTopology> analyze_components(const Surface& s);

// Counts, Euler characteristic, components, watertightness and orientation of a section.
// Throws std::logic_error when a triangle names a vertex the surface does not have (an engine
// bug, never an input's fault).
SurfaceTopology analyze(const Surface& s);

}  // namespace hs
