// 4-normals: of a tetrahedron in R^4, and volume-weighted at the vertices (docs/DESIGN.md,
// "Colours").
#pragma once

#include <glm/vec4.hpp>

#include "complex/complex.h"

namespace hs {

// The 4-normal of a tetrahedron: the generalized cross product N of its edge vectors
// e1 = x1 - x0, e2 = x2 - x0, e3 = x3 - x0, with det(e1, e2, e3, N) > 0. |N| is six times the
// tetrahedron's 3-volume, so sums of these are volume-weighted.
glm::dvec4 tet_normal4(const glm::dvec4& x0, const glm::dvec4& x1, const glm::dvec4& x2,
                       const glm::dvec4& x3);

// normal4[v] = normalized sum of tet_normal4 over the tetrahedra incident to v.
void compute_vertex_normals(TetComplex& c);

}  // namespace hs
