// A part made by Gmsh from a CAD model, with a field on it: the data a simulation user brings,
// made on the spot, for the README's worked example, the tests and the benchmarks.
//
// The model (Gmsh's OpenCASCADE kernel): the box [-1, 1] x [-1, 1] x [-0.5, 0.5] less a
// cylinder of radius 0.3 along z through (0.35, 0) (a solid torus: its boundary is a torus).
// Gmsh meshes it with tetrahedra of size about `size`; the point field "temperature" is a hot
// spot over a gradient,
//   T(x, y, z) = 20 + 60 exp(-((x + 0.45)^2 + y^2 + z^2) / 0.1) + 10 z,
// so its isosurfaces are closed spheres around the hot spot at high T, sheets across the box
// at low T, and discs, annuli and others between, where they meet the hole and the faces.
#pragma once

#include <cmath>
#include <string>

namespace hs {

struct GmshPartOptions {
  double size = 0.1;   // target tetrahedron edge length, 0.005..1
  int msh_version = 4; // 2 (MSH 2.2) or 4 (MSH 4.1)
  bool binary = false;
};

// The temperature above.
inline double gmsh_part_temperature(double x, double y, double z) {
  return 20.0 + 60.0 * std::exp(-((x + 0.45) * (x + 0.45) + y * y + z * z) / 0.1) + 10.0 * z;
}

// Meshes the part with Gmsh and writes it to PATH (.msh) with the field as $NodeData, by the
// output rules of files/atomic_file.h. Throws std::invalid_argument (options), FileError
// (the output), std::runtime_error (Gmsh missing or failing, in one line). Gmsh runs in a
// process of its own (import/gmsh_helper.cpp says why).
void make_gmsh_part(const std::string& path, const GmshPartOptions& options = {});

}  // namespace hs
