// A tetrahedral mesh as a user's file would hold it, made by TetGen: the Delaunay
// tetrahedralization of the eight corners of a box and random points inside (a fixed seed), so
// the mesh fills the box exactly. For the tests and the benchmarks of imported meshes.
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "import/tet_mesh.h"

namespace hs {

// `points` >= 0 random points in the box [lo, hi] (uniform, from `seed`) and its corners;
// no point arrays. Throws std::invalid_argument for an empty box, std::runtime_error when
// TetGen fails.
TetMesh tetgen_box_mesh(std::int64_t points, std::uint64_t seed, const glm::dvec3& lo = glm::dvec3(0.0),
                        const glm::dvec3& hi = glm::dvec3(1.0));

}  // namespace hs
