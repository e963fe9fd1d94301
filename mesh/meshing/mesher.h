// From a model to a closed, validated tet complex: sites, TetGen, gluing, orientation,
// renumbering, vertex 4-normals (docs/DESIGN.md, "Data flow and modules").
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "complex/complex.h"
#include "complex/validate.h"
#include "meshing/model.h"
#include "meshing/sites.h"

namespace hs {

struct MeshStage {
  std::string name;
  double seconds = 0.0;
};

struct MeshReport {
  std::vector<MeshStage> stages;
  std::int64_t sites = 0, corners = 0, on_edges = 0, on_facets = 0, interior = 0;
  std::int64_t steiner_points = 0;       // points TetGen added (inside P only)
  std::int64_t boundary_triangles = 0;   // triangles on the boundary of P, before gluing
  Topology topology;                     // of the finished complex, from its validation
  double total_seconds() const;
};

// Called with one line at the start of each long step ("tetgen: 6500 points, 1204 facets").
using ProgressFn = std::function<void(const std::string&)>;

// Meshes P over curvature-driven sites with TetGen (a PLC whose boundary triangles are the
// shared triangulations of the identified facets; switches -pYMnzQ: no Steiner point on the
// boundary), glues identified facets, orients every tetrahedron positively in P, renumbers for
// locality and computes vertex 4-normals. The result passes validate(). Throws
// std::runtime_error (TetGen failure, a boundary triangle TetGen did not keep, identified
// points that phi maps apart, a complex that fails validation) and std::invalid_argument
// (bad model or options).
TetComplex mesh_model(const Model& model, const SiteOptions& options, MeshReport* report = nullptr,
                      const ProgressFn& progress = {});

}  // namespace hs
