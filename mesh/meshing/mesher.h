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
  // The seam construction (Seams::Delaunay): copies of sites triangulated with them, the Lloyd
  // iterations run, and the Delaunay metric diag(scale)^2.
  std::string seams = "constrained";     // or "delaunay"
  std::int64_t seam_copies = 0;
  int relaxed = 0;
  std::int64_t sliver_sites_moved = 0;   // sites perturb_slivers left moved
  double metric_scale[3] = {1.0, 1.0, 1.0};
  // The largest distance in R^4 from an edge's midpoint to phi at the midpoint of its ends in P
  // (over every edge, or an even sample of 200,000 edge visits on a large mesh): how far the PL
  // image strays from phi(P). Negative when not measured.
  double chord_error = -1.0;
  Topology topology;                     // of the finished complex, from its validation
  double total_seconds() const;
};

// Called with one line at the start of each long step ("tetgen: 6500 points, 1204 facets").
using ProgressFn = std::function<void(const std::string&)>;

// Meshes P over sites sized by options.density. A box (model.domain.box) with Seams::Delaunay:
// relaxed sites, triangulated across the identified faces (meshing/seam_delaunay.h). Any
// other P, or Seams::Constrained: TetGen on a PLC whose boundary triangles are the shared
// triangulations of the identified facets (switches -pYMnzQ: no Steiner point on the
// boundary), whose identified facets are then glued. Either way every tetrahedron is oriented
// positively in P, the complex renumbered for locality, vertex 4-normals computed (exact from
// phi's derivatives; on a non-orientable manifold normal lines, with either sign). The result passes validate(). Throws
// std::runtime_error (TetGen failure, a mesh too coarse for the gluing, identified points
// that phi maps apart, a complex that fails validation) and std::invalid_argument (bad model
// or options).
TetComplex mesh_model(const Model& model, const SiteOptions& options, MeshReport* report = nullptr,
                      const ProgressFn& progress = {});

// The provenance mesh_model gives its complex: the model, sites, seed and the method
// ("torus3 a=4 b=2 sites=6500 seed=1 density=image seams=delaunay relax=4 slivers=3"), so that
// a file says how it was made and a cache can tell a mesh of another method.
std::string mesh_provenance(const Model& model, const SiteOptions& options);

}  // namespace hs
