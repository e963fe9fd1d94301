// .vtu and legacy .vtk, read by VTK in hyperslice-vtk (import/vtk_helper.cpp;
// import/helper_process.h says why a process; import/mesh_answer.h: its answer).
#include <stdexcept>

#include "files/atomic_file.h"
#include "import/helper_process.h"
#include "import/mesh_answer.h"
#include "import/tet_mesh.h"

namespace hs {

bool built_with_vtk() {
#ifdef HS_WITH_VTK
  return true;
#else
  return false;
#endif
}

TetMesh read_vtk_mesh(const std::string& path) {
  if (!built_with_vtk())
    throw FileError(path, "this hyperslice was built without VTK: rebuild with -DHS_WITH_VTK=ON (Debian libvtk9-dev) to read .vtu and .vtk");
  try {
    detail::ScratchFolder scratch;
    const std::string answer_path = scratch.file("mesh.bin");
    detail::run_helper("hyperslice-vtk", {"read", path, answer_path}, scratch, "VTK");
    return detail::read_mesh_answer(answer_path, path);
  } catch (const FileError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw FileError(path, e.what());
  }
}

}  // namespace hs
