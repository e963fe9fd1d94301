// From a model to a closed, validated tet complex: sites, TetGen, gluing, orientation,
// renumbering, vertex 4-normals (DESIGN.md, data flow, `mesh/`).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "complex.h"
#include "model.h"
#include "sites.h"
#include "validate.h"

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

// The unit 3-sphere: the boundary of the 16-cell, `level` times subdivided at edge midpoints
// (each tetrahedron into eight), vertices projected radially onto S^3. Oriented by
// breadth-first search, 4-normals outward. 16 * 8^level tetrahedra; level in [0, 6].
TetComplex make_sphere3(int level, MeshReport* report = nullptr, const ProgressFn& progress = {});

// Applies the locality order (Hilbert vertices, tetrahedra sorted by vertex) to a complex
// given by positions and tet_vertices, before gluing; `tet_payload` arrays (4 per tet) are
// permuted along with the tetrahedra.
void renumber_for_locality(TetComplex& c, std::vector<std::vector<std::int32_t>*> tet_payload = {},
                           std::vector<std::int64_t>* tet_order = nullptr);

}  // namespace hs
