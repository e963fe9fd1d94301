// hyperslice-vtk: VTK's readers in a process of its own (import/helper_process.h says why),
// confined (import/sandbox.h). Internal to hyperslice_import.
//
//   hyperslice-vtk read MESH.vtu|MESH.vtk OUT     the mesh in import/mesh_answer.h's layout
//
// Errors: one line on stderr (the problem, without the file's name: hyperslice adds it), exit
// status 1.
#include <iostream>
#include <string>

#include "files/atomic_file.h"
#include "import/mesh_answer.h"
#include "import/sandbox.h"
#include "import/vtk_file.h"

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "--help" || mode == "-h") {
    std::cout << "hyperslice-vtk: VTK's readers in a process of their own, run by hyperslice (import of .vtu, .vtk)\n"
                 "usage: hyperslice-vtk read MESH OUT\n";
    return 0;
  }
  if (mode != "read" || argc != 4) {
    std::cerr << "usage: hyperslice-vtk read MESH OUT (run by hyperslice)\n";
    return 2;
  }
  const std::string path = argv[2], out = argv[3];
  hs::detail::remove_scratch_when_stopped(out);
  (void)hs::detail::limit_memory_to_available();  // best effort: the declared sizes are checked too
  const std::string why = hs::detail::forbid_new_programs();
  if (!why.empty()) {
    std::cerr << "cannot confine VTK: " << why << "\n";
    return 1;
  }
  try {
    const hs::TetMesh m = hs::read_vtk_file(path);
    if (!hs::detail::write_mesh_answer(m, out)) {
      std::cerr << "cannot write the answer\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::string message = e.what();
    if (message.rfind(path + ": ", 0) == 0) message = message.substr(path.size() + 2);
    std::cerr << message << "\n";
    return 1;
  }
  return 0;
}
