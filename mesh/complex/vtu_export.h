// The complex as VTK XML UnstructuredGrid, for ParaView and VTK.
#pragma once

#include <string>

#include "files/atomic_file.h"
#include "complex/complex.h"

namespace hs {

// How the points of R^4 become the VTU's points (ParaView shows three coordinates). Xyz (the
// default) drops w, so a 3-sphere shows as a doubly covered ball; Xyw, Xzw, Yzw drop another
// axis; Stereographic projects from a pole on the complex's bounding sphere (centre c, the
// mean of the vertices; radius r, the farthest vertex from it): with q = (x - c) / r,
// p = (q - (q.u) u) / (1 - q.u) in an orthonormal basis of u's complement, which maps the
// unit 3-sphere one to one onto R^3. The pole's direction u is kStereographicPole, chosen off
// the axes and the diagonals so that no vertex of a symmetric mesh (the 16-cell's, sphere3's)
// sits on it; a vertex within 1e-6 of it would be sent far, but finite.
enum class VtuProjection { Xyz, Xyw, Xzw, Yzw, Stereographic };
// Unit length (to float precision): (0.1, 0.2, 0.3, sqrt(0.86)).
inline constexpr double kStereographicPole[4] = {0.1, 0.2, 0.3, 0.92736184954957};

// "xyz", "xyw", "xzw", "yzw", "stereographic"; throws std::invalid_argument naming the choices.
VtuProjection parse_vtu_projection(const std::string& name);
const char* vtu_projection_name(VtuProjection p);

// Points by `projection`; point data "w" (the fourth coordinate alone, the active scalars: a
// ParaView Contour on it gives the sections w = d), the field by its name on a field's graph
// (F = w / K), "R4" (all four coordinates), "normal4" and "param" (a model's point of P, where
// the complex has one: not sphere3, not imported meshes); cell data "tet" (the tetrahedron
// id); field data "projection", the projection's number (VtuProjection: 0 xyz, 1 xyw, 2 xzw,
// 3 yzw, 4 stereographic; no strings, which meshio refuses). The appended arrays
// zlib-compressed as ParaView saves them, unless !compress (files/vtk_xml.h). Written by the
// rules of files/atomic_file.h (into `set` when given). Throws FileError.
void write_vtu(const TetComplex& c, const std::string& path, OutputSet* set = nullptr,
               VtuProjection projection = VtuProjection::Xyz, bool compress = true);

}  // namespace hs
