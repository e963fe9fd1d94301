// From a tetrahedral mesh with point fields to a tet complex in R^4 (docs/DESIGN.md, "Imported
// meshes and isosurfaces"): the graph (x, y, z, K F) of a scalar field F, whose sections by
// w = K f are F's isosurfaces, or an immersion given by four point coordinates.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "complex/complex.h"
#include "complex/validate.h"
#include "import/tet_mesh.h"
#include "meshing/mesher.h"

namespace hs {

struct ImportOptions {
  // The graph of this scalar point array, scaled by field_scale (finite, nonzero)...
  std::string field;
  double field_scale = 1.0;
  // ... or the immersion by one 4-component point array (the R4 array of `mesh --vtu`) or
  // four 1-component ones. Exactly one of field and position4 is given.
  std::vector<std::string> position4;
};

struct ImportReport {
  std::string format;
  std::int64_t file_points = 0, file_tets = 0;
  std::map<std::string, std::int64_t> skipped_solids, ignored_lower_dim;
  std::int64_t unused_points = 0;      // points of no tetrahedron, dropped
  std::int64_t coincident_points = 0;  // distinct points at the same place (a non-conforming mesh), kept apart
  std::int64_t reoriented = 0;         // tetrahedra whose labels were swapped to orient them
  bool orientable = true;
  std::vector<MeshStage> stages;
  Topology topology;
};

using ImportProgress = ProgressFn;

// Builds the complex from the mesh: checks the arrays (present, the right number of components,
// finite), drops unused points, finds coincident ones (reported, not merged), refuses
// degenerate tetrahedra (zero 3-volume for a graph) and orients the others (by their 3-volume
// for a graph; by a search over the gluings for an immersion, keeping the file's labels where
// the complex is not orientable), renumbers for locality, glues facets by shared point ids,
// computes vertex 4-normals and validates. Throws FileError naming the file and the array,
// cell (the file's id) or point at fault, and std::invalid_argument for bad options.
TetComplex complex_from_mesh(const TetMesh& mesh, const ImportOptions& options, ImportReport* report = nullptr,
                             const ImportProgress& progress = {});

// read_tet_mesh, then complex_from_mesh.
TetComplex import_complex(const std::string& path, const ImportOptions& options, ImportReport* report = nullptr,
                          const ImportProgress& progress = {});

}  // namespace hs
