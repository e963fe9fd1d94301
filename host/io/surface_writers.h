// Writers for cross-section surfaces, in the formats other tools read. Each writes to a
// temporary name and renames it into place, and throws FileError on failure.
#pragma once

#include <string>

#include "engine/surface.h"

namespace hs {

// PLY, binary little-endian: vertex x y z nx ny nz (float) red green blue (uchar) angle
// (float); face vertex_indices (uchar count, uint indices).
void write_ply(const Surface& s, const std::string& path);
// Wavefront OBJ with vertex normals (v, vn, f a//a b//b c//c).
void write_obj(const Surface& s, const std::string& path);
// VTK XML PolyData: point arrays Normals (3), angle (1), rgb (3 x UInt8); triangles as Polys.
void write_vtp(const Surface& s, const std::string& path);
// By extension: .ply, .obj or .vtp; throws std::invalid_argument for anything else.
void write_surface(const Surface& s, const std::string& path);
// The check write_surface makes of the extension, without writing.
void check_surface_path(const std::string& path);

}  // namespace hs
