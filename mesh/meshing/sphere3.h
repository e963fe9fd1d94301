// The unit 3-sphere as a tet complex: no model P, no TetGen.
#pragma once

#include "meshing/mesher.h"

namespace hs {

// The boundary of the 16-cell, `level` times subdivided at edge midpoints (each tetrahedron
// into eight), vertices projected radially onto S^3. Oriented by breadth-first search,
// 4-normals outward. 16 * 8^level tetrahedra; throws std::invalid_argument unless level is in
// [0, 6].
TetComplex make_sphere3(int level, MeshReport* report = nullptr, const ProgressFn& progress = {});

}  // namespace hs
