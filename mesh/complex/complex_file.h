// The complex file (.hsc): the flattened complex in a versioned, checksummed binary format
// (docs/DESIGN.md, "The complex file").
//
// Layout (little-endian), version 1:
//   header, 48 bytes: magic "HSLCPLX\0", u32 version, u32 flags (1 = param, 2 = normal4),
//     u64 vertices, u64 tetrahedra, u32 provenance bytes, u32 reserved (0), u64 checksum of
//     everything after the header;
//   provenance (UTF-8), position f32[4V], param f32[3V] (flag 1), normal4 f32[4V] (flag 2),
//   tet_vertices i32[4T], adj i32[4T], pmt u8[4T].
#pragma once

#include <cstdint>
#include <string>

#include "complex/atomic_file.h"
#include "complex/complex.h"

namespace hs {

constexpr std::uint32_t kComplexFileVersion = 1;

// Throws FileError when the file cannot be written.
void save_complex(const TetComplex& c, const std::string& path);

// Checks magic, version, sizes against the file's length, the checksum, and index ranges
// (vertex ids, neighbour ids, permutation codes); throws FileError naming the file and the
// field on the first problem. Does not run validate().
TetComplex load_complex(const std::string& path);

}  // namespace hs
