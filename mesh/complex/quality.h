// The shape of a complex's tetrahedra as they lie in R^4 (each measured in its own 3-space,
// the affine span of its four points): dihedral angles, radius-edge ratios, edge lengths. A
// sliver (four nearly coplanar points with no short edge) has a dihedral angle near 0 or 180
// degrees and a large radius-edge ratio; the regular tetrahedron has 70.53 degrees at every
// edge and a ratio of sqrt(6) / 4 = 0.612, the least any tetrahedron has.
#pragma once

#include <cstdint>

#include "complex/complex.h"

namespace hs {

struct MeshQuality {
  std::int64_t tets = 0;
  // Per tetrahedron its smallest dihedral angle (degrees): the smallest over the complex, the
  // 1st percentile, and the shares below 10 and 5 degrees.
  double min_dihedral = 0.0, p1_dihedral = 0.0, below_10 = 0.0, below_5 = 0.0;
  // Circumradius over the shortest edge: median, 99th percentile, largest.
  double radius_edge_median = 0.0, radius_edge_p99 = 0.0, radius_edge_max = 0.0;
  // Edge lengths in R^4 over every tetrahedron's six edges: shortest and longest.
  double edge_min = 0.0, edge_max = 0.0;
};

// Measures every tetrahedron (O(T) time in double precision, 8 bytes per tetrahedron kept for
// the percentiles). A degenerate one (its points in a
// plane or a line) has a smallest dihedral angle of 0 and an infinite radius-edge ratio.
// Preconditions: ids in range (check_structure, complex/validate.h). An empty complex gives
// all zeros.
MeshQuality measure_quality(const TetComplex& c);

// The quality of one tetrahedron p0..p3 in R^4: its smallest and largest dihedral angles
// (degrees) and its radius-edge ratio.
struct TetShape {
  double min_dihedral = 0.0, max_dihedral = 0.0, radius_edge = 0.0;
};
TetShape tet_shape(const glm::dvec4& p0, const glm::dvec4& p1, const glm::dvec4& p2, const glm::dvec4& p3);

}  // namespace hs
