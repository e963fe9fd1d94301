// The complex file (.hsc): the flattened complex in a versioned, checksummed binary format
// (docs/DESIGN.md, "The complex file").
//
// Layout (little-endian), version 1:
//   header, 48 bytes: magic "HSLCPLX\0", u32 version, u32 flags (1 = param, 2 = normal4,
//     4 = the normal4 are the immersion's exact normals, 8 = a graph complex's field),
//     u64 vertices, u64 tetrahedra, u32 provenance bytes, u32 field name bytes (0 without
//     flag 8, at least 1 with it), u64 checksum of everything after the header;
//   provenance (UTF-8), field name (UTF-8) and f64 field scale (flag 8), position f32[4V],
//   param f32[3V] (flag 1), normal4 f32[4V] (flag 2), tet_vertices i32[4T], adj i32[4T],
//   pmt u8[4T].
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "files/atomic_file.h"
#include "complex/complex.h"
#include "complex/validate.h"

namespace hs {

constexpr std::uint32_t kComplexFileVersion = 1;

// Writes the file by the rules of files/atomic_file.h (into `set` when given). Throws
// FileError when it cannot be written.
void save_complex(const TetComplex& c, const std::string& path, OutputSet* set = nullptr);

// Refuses anything but a regular file at once (a FIFO or a device would block); checks magic,
// version, flags, the field name's length, sizes against the file's length, the checksum, and index
// ranges (vertex ids, neighbour ids, permutation codes); throws FileError naming the file and
// the field on the first problem. The provenance comes back as valid UTF-8 without control
// characters (sanitized_utf8). Does not run validate(): see load_valid_complex.
TetComplex load_complex(const std::string& path);

// load_complex's checks on the bytes of a file already in memory (`path` names it in errors):
// the seam the fuzz target drives.
TetComplex parse_complex(const std::string& path, const char* data, std::size_t bytes);

// The trust boundary of every command that uses a complex: load_complex, then validate(); a
// complex that breaks an invariant is refused with FileError "PATH: not a valid complex:
// <the first broken invariant>". The validation is returned through `validation` when given.
TetComplex load_valid_complex(const std::string& path, Validation* validation = nullptr);

// `in` with every invalid UTF-8 sequence and every control character replaced by U+FFFD.
std::string sanitized_utf8(const std::string& in);

}  // namespace hs
