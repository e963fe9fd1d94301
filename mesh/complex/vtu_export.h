// The complex as VTK XML UnstructuredGrid, for ParaView and VTK.
#pragma once

#include <string>

#include "complex/atomic_file.h"
#include "complex/complex.h"

namespace hs {

// Points are the first three coordinates in R^4; point data "R4" (all four), "normal4" and
// "param" (where present); cell data "tet" (the tetrahedron id). Written by the rules of
// complex/atomic_file.h (into `set` when given). Throws FileError.
void write_vtu(const TetComplex& c, const std::string& path, OutputSet* set = nullptr);

}  // namespace hs
