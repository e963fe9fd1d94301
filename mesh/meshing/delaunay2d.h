// Delaunay triangulation of a convex polygon with points on its sides and inside.
//
// The mesher uses it for the identified facets of P: each pair gets one triangulation, placed
// on both facets, so the two are congruent by construction (a Delaunay triangulation of the
// points alone is not unique where points are cocircular, as the square's corners are).
#pragma once

#include <array>
#include <vector>

#include <glm/vec2.hpp>

namespace hs {

struct PolygonTriangulation {
  std::vector<std::array<int, 3>> triangles;  // point indices, counter-clockwise
  std::vector<int> dropped;  // interior points that fell exactly on an edge and were left out
};

// corners: the polygon's corners, counter-clockwise, strictly convex.
// side_points[k]: the points on side corners[k] -> corners[k+1], in order along it.
// interior: points strictly inside. Incremental insertion with Lawson flips (Delaunay up to
// floating point; every boundary side piece is an edge). Throws std::runtime_error when an
// interior point lies outside the polygon.
PolygonTriangulation triangulate_convex_polygon(const std::vector<glm::dvec2>& points,
                                                const std::vector<int>& corners,
                                                const std::vector<std::vector<int>>& side_points,
                                                const std::vector<int>& interior);

}  // namespace hs
