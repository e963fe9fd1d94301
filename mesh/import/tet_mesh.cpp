#include "import/tet_mesh.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "files/atomic_file.h"

namespace hs {

const PointArray* TetMesh::array(const std::string& name) const {
  for (const auto& a : arrays)
    if (a.name == name) return &a;
  return nullptr;
}

std::string TetMesh::array_names() const {
  if (arrays.empty()) return "none";
  std::string out;
  for (const auto& a : arrays) out += (out.empty() ? "" : ", ") + a.name + " (" + std::to_string(a.components) + ")";
  return out;
}

namespace {

std::string extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return e;
}

}  // namespace

TetMesh read_tet_mesh(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw FileError(path, std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw FileError(path, "not a regular file");
  const std::string e = extension(path);
  TetMesh m;
  if (e == ".vtu" || e == ".vtk") m = read_vtk_mesh(path);
  else if (e == ".msh") m = read_gmsh_mesh(path);
  else throw FileError(path, "unknown mesh format '" + e + "': expected .vtu, .vtk (VTK) or .msh (Gmsh)");
  if (m.tets.empty()) {
    std::string others;
    for (const auto& [type, n] : m.skipped_solids) others += (others.empty() ? "" : ", ") + std::to_string(n) + " " + type;
    throw FileError(path, "no linear tetrahedra to slice" + (others.empty() ? std::string() : " (found " + others + ")"));
  }
  return m;
}

}  // namespace hs
