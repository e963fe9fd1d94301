// Files: the flattened complex in a versioned binary format, and VTK XML UnstructuredGrid.
//
// Binary layout (little-endian), version 1:
//   header, 48 bytes: magic "HSLCPLX\0", u32 version, u32 flags (1 = param, 2 = normal4),
//     u64 vertices, u64 tetrahedra, u32 provenance bytes, u32 reserved (0), u64 checksum of
//     everything after the header;
//   provenance (UTF-8), position f32[4V], param f32[3V] (flag 1), normal4 f32[4V] (flag 2),
//   tet_vertices i32[4T], adj i32[4T], pmt u8[4T].
#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

#include "complex.h"

namespace hs {

// An error about a file: what() is "FILE: problem", naming the field where there is one.
class FileError : public std::runtime_error {
 public:
  FileError(const std::string& path, const std::string& problem)
      : std::runtime_error(path + ": " + problem) {}
};

constexpr std::uint32_t kComplexFileVersion = 1;

// Writes through `write` to a temporary name beside `path`, then renames it into place, so a
// failure leaves no half-written file. Throws FileError.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// Throws FileError when the file cannot be written.
void save_complex(const TetComplex& c, const std::string& path);

// Checks magic, version, sizes against the file's length, the checksum, and index ranges
// (vertex ids, neighbour ids, permutation codes); throws FileError naming the file and the
// field on the first problem. Does not run validate().
TetComplex load_complex(const std::string& path);

// The tetrahedra as VTK XML UnstructuredGrid (raw appended binary): points are the first three
// coordinates in R^4, point data "R4" (all four), "normal4" and "param" (where present), cell
// data "tet" (the tetrahedron id). Throws FileError.
void write_vtu(const TetComplex& c, const std::string& path);

// 64-bit checksum of a byte range (a word-wise multiply-xorshift hash), as the file uses.
std::uint64_t checksum64(const void* data, std::size_t bytes, std::uint64_t seed = 0x243F6A8885A308D3ull);

}  // namespace hs
