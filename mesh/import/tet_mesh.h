// A tetrahedral mesh of a region of R^3 as a file holds it, read by the field's own libraries:
// VTK for .vtu and legacy .vtk, Gmsh's SDK for .msh (docs/DESIGN.md, "Imported meshes and
// isosurfaces"). Nothing here is checked beyond what reading needs; import.h turns it into a
// complex and checks everything.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace hs {

// A point array: `components` values per point, point-major.
struct PointArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

struct TetMesh {
  std::string file;                    // the path it was read from, for messages
  std::string format;                  // "VTK XML UnstructuredGrid", "VTK legacy", "Gmsh 4.1 ASCII", ...
  std::vector<glm::dvec3> points;
  std::vector<std::int64_t> tets;      // four point indices per tetrahedron, as in the file
  std::vector<std::int64_t> cell_ids;  // each tetrahedron's id in the file (VTK cell id, Gmsh element tag)
  std::vector<PointArray> arrays;      // point data (VTK) or node data (Gmsh views, first step)
  // Cells that are not linear tetrahedra, by type name: solid ones (hexahedra, quadratic
  // tetrahedra, ...) are skipped and reported; lower-dimensional ones (boundary triangles,
  // lines) are ignored as a mesh file's usual companions.
  std::map<std::string, std::int64_t> skipped_solids, ignored_lower_dim;

  std::int64_t num_tets() const { return static_cast<std::int64_t>(tets.size() / 4); }
  const PointArray* array(const std::string& name) const;
  std::string array_names() const;  // "a (1), b (3)" or "none", for messages
};

// Reads FILE by its extension: .vtu (VTK XML UnstructuredGrid), .vtk (VTK legacy unstructured
// grid), .msh (Gmsh, versions 2 and 4, ASCII or binary). Refuses anything but a regular file
// first (a FIFO would block). Throws FileError naming the file and the problem: unreadable,
// not that format, no tetrahedra, a format whose library this build lacks (one line naming
// the CMake option: -DHS_WITH_VTK=ON or -DHS_WITH_GMSH=ON).
TetMesh read_tet_mesh(const std::string& path);

// The readers themselves (read_tet_mesh dispatches); each exists in every build and throws
// FileError where its library was left out.
TetMesh read_vtk_mesh(const std::string& path);
TetMesh read_gmsh_mesh(const std::string& path);

// "" when FILE begins as an MSH file ($MeshFormat, or the legacy $NOD, after blank space),
// else why not. read_gmsh_mesh refuses anything else before Gmsh sees a byte: Gmsh would
// parse it as a .geo script, a language that runs shell commands.
std::string msh_header_problem(const std::string& path);

// "" when the counts of FILE's $Nodes and $Elements sections (MSH 1, 2 or 4, ASCII or binary)
// fit the bytes it has and half the memory this machine has available, else why not:
// checked before Gmsh, which allocates what a file declares (a 100-byte file declaring a
// billion nodes took 23 GB).
std::string msh_size_problem(const std::string& path);

// Whether this build reads each family of formats.
bool built_with_vtk();
bool built_with_gmsh();

}  // namespace hs
