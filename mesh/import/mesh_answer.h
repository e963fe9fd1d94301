// The answer a reader process gives hyperslice (hyperslice-gmsh for .msh, hyperslice-vtk for
// .vtu and .vtk: the field's libraries run in processes of their own, so that what they do on
// a hostile file, a crash included, stays there; docs/DESIGN.md, "Trust and safety"). Internal
// to hyperslice_import and its helpers.
//
// Layout, little-endian as written: "HSMESH1\0"; u64 P, f64[3P] points; u64 T, i64[4T] point
// indices, i64[T] cell ids; u64 K, K x (u8 solid, u32 n, name[n], i64 count) cells that are
// not linear tetrahedra; u64 A, A x (u32 n, name[n], i32 components, f64[P components]) point
// arrays. The format line of TetMesh is the helper's to set: u32 n, text[n] after the magic.
//
// The writer is header-only: hyperslice-gmsh links Gmsh and nothing of hyperslice's libraries
// (import/gmsh_helper.cpp says why).
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

#include "import/tet_mesh.h"

namespace hs::detail {

inline constexpr char kMeshAnswerMagic[8] = {'H', 'S', 'M', 'E', 'S', 'H', '1', '\0'};

// Writes `m` in the layout above. Returns false when the file could not be written.
inline bool write_mesh_answer(const TetMesh& m, const std::string& path) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  auto put = [&](const auto& v) { f.write(reinterpret_cast<const char*>(&v), sizeof v); };
  auto put_string = [&](const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    f.write(s.data(), static_cast<std::streamsize>(s.size()));
  };
  f.write(kMeshAnswerMagic, sizeof kMeshAnswerMagic);
  put_string(m.format);
  put(static_cast<std::uint64_t>(m.points.size()));
  f.write(reinterpret_cast<const char*>(m.points.data()), static_cast<std::streamsize>(sizeof(glm::dvec3) * m.points.size()));
  put(static_cast<std::uint64_t>(m.cell_ids.size()));
  f.write(reinterpret_cast<const char*>(m.tets.data()), static_cast<std::streamsize>(8 * m.tets.size()));
  f.write(reinterpret_cast<const char*>(m.cell_ids.data()), static_cast<std::streamsize>(8 * m.cell_ids.size()));
  put(static_cast<std::uint64_t>(m.skipped_solids.size() + m.ignored_lower_dim.size()));
  for (const auto* group : {&m.skipped_solids, &m.ignored_lower_dim})
    for (const auto& [name, n] : *group) {
      put(static_cast<std::uint8_t>(group == &m.skipped_solids));
      put_string(name);
      put(n);
    }
  put(static_cast<std::uint64_t>(m.arrays.size()));
  for (const PointArray& a : m.arrays) {
    put_string(a.name);
    put(static_cast<std::int32_t>(a.components));
    f.write(reinterpret_cast<const char*>(a.values.data()), static_cast<std::streamsize>(8 * a.values.size()));
  }
  f.flush();
  return static_cast<bool>(f);
}

// Reads an answer into a TetMesh whose `file` is `file`. Every count is checked against the
// bytes left. Throws std::runtime_error ("the answer is truncated", "not in the expected
// layout").
TetMesh read_mesh_answer(const std::string& path, const std::string& file);

}  // namespace hs::detail
