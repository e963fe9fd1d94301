// A .vtu (VTK XML UnstructuredGrid) or legacy .vtk (UNSTRUCTURED_GRID) file read by VTK's own
// readers, in this process: the body of hyperslice-vtk (import/vtk_helper.cpp). hyperslice
// itself reads through read_vtk_mesh (import/tet_mesh.h), which runs the helper.
#pragma once

#include <string>

#include "import/tet_mesh.h"

namespace hs {

// Reads PATH by its extension (.vtu, else legacy). Before VTK allocates, the sizes the file
// declares are checked against the bytes it has and the memory the machine has; any error or
// warning VTK reports (output window, logger, the reader's observers) refuses the file, and
// none of it reaches stderr. Throws FileError naming the file and the problem.
TetMesh read_vtk_file(const std::string& path);

// The checks read_vtk_file makes before VTK reads a byte: the declared points and cells (a
// .vtu's pieces, a legacy file's POINTS and CELLS lines) against the memory and against what
// the cells could use, and a .vtu's raw appended block headers against the file's size.
// Throws FileError.
void check_vtk_declarations(const std::string& path);

}  // namespace hs
