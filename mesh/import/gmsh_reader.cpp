// Gmsh's .msh, versions 2 and 4, ASCII and binary, read by Gmsh's SDK in hyperslice-gmsh
// (import/gmsh_helper.cpp: the process and its reasons; import/mesh_answer.h: its answer).
#include <fstream>
#include <stdexcept>

#include "complex/atomic_file.h"
#include "import/helper_process.h"
#include "import/mesh_answer.h"
#include "import/tet_mesh.h"

namespace hs {

bool built_with_gmsh() {
#ifdef HS_WITH_GMSH
  return true;
#else
  return false;
#endif
}

std::string msh_header_problem(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return "cannot open for reading";
  char head[64] = {};
  f.read(head, sizeof head);
  const std::string text(head, static_cast<std::size_t>(f.gcount()));
  // Gmsh parses a .msh that is not MSH as a .geo script, whose SystemCall runs a shell
  // command: only a file that starts as MSH does (after blank space) reaches Gmsh.
  std::size_t at = 0;
  while (at < text.size() && (text[at] == ' ' || text[at] == '\t' || text[at] == '\r' || text[at] == '\n')) ++at;
  for (const std::string tag : {"$MeshFormat", "$NOD"}) {
    const std::size_t end = at + tag.size();
    if (text.compare(at, tag.size(), tag) == 0 && end < text.size() && (text[end] == '\n' || text[end] == '\r'))
      return "";
  }
  return "not an MSH file: it must begin with $MeshFormat (or the legacy $NOD); only MSH meshes are read, never Gmsh "
         "scripts (.geo)";
}

TetMesh read_gmsh_mesh(const std::string& path) {
  if (!built_with_gmsh())
    throw FileError(path, "this hyperslice was built without Gmsh: rebuild with -DHS_WITH_GMSH=ON (Debian libgmsh-dev) to read .msh");
  const std::string header = msh_header_problem(path);
  if (!header.empty()) throw FileError(path, header);
  try {
    detail::ScratchFolder scratch;
    const std::string answer_path = scratch.file("mesh.bin");
    detail::run_helper("hyperslice-gmsh", {"read", path, answer_path}, scratch, "Gmsh");
    return detail::read_mesh_answer(answer_path, path);
  } catch (const std::runtime_error& e) {
    throw FileError(path, e.what());
  }
}

}  // namespace hs
