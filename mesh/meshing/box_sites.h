// Sites for a box with identified faces, triangulated across its seams (docs/DESIGN.md, "Sizing
// by the image" and "The seams"): a density from the curvature in the image's metric, Monte
// Carlo sites by it, then Lloyd relaxation toward a centroidal Voronoi tessellation.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "meshing/model.h"
#include "meshing/seam_delaunay.h"
#include "meshing/sites.h"

namespace hs {

// Sites per unit volume of P (up to the constant that makes --sites of them), on the curvature
// lattice, and the constant metric the Delaunay step uses.
struct Sizing {
  CurvatureField field;  // the density's shape: field.at(p) * sites / field.integral() per unit volume
  // The Delaunay metric diag(scale)^2: for SiteDensity::Image the root mean square of the
  // lengths of d phi / d p_k over P (phi's average stretch along each axis), for Paper 1.
  glm::dvec3 scale{1.0};
};

// Image: in the Delaunay metric (lengths along axis k times scale[k], so the image's lengths
// on average), the sites are spaced so that every edge strays about as far from phi(P): the
// cell's sample is lambda^(3/2), lambda the largest |eigenvalue| of S^-1 h S^-1 (h the second
// fundamental form, S = diag(scale); with CurvatureMeasure::GaussKronecker the geometric mean
// of the three), floored at options.floor_fraction of the mean sample. Paper: sample_curvature (the
// curvature per unit volume of P). Throws std::domain_error where phi is not an immersion.
Sizing size_sites(const Model& model, const SiteOptions& options);

struct BoxSiteSet {
  std::vector<glm::dvec3> points;  // one per vertex: identified faces carry no copies
  std::int64_t corners = 0, on_edges = 0, on_facets = 0, interior = 0;  // (on free faces)
  int relaxed = 0;                 // Lloyd iterations run (relax_box_sites)
  std::int64_t fixed = 0;          // points[0, fixed) lie on free faces: relaxation keeps them
  // Per point, bit a set where coordinate a lies on a free face and stays there (7: a corner;
  // 0: an interior site).
  std::vector<std::uint8_t> pinned;
  Sizing sizing;
  double density_scale = 1.0;      // sites per unit volume of P = density_scale * sizing.field.at(p)
  double density(const glm::dvec3& p) const { return density_scale * sizing.field.at(p); }
};

// Sites in the box P of `model` (model.domain.box set): on its free faces, their edges and
// corners (density^(2/3) per area by rejection, density^(1/3) per length at jittered
// quantiles, in the Delaunay metric), Monte Carlo inside. Reproducible bit for bit for a seed.
// Throws std::invalid_argument for fewer than 8 sites, a box that is not one, or a box too
// thin for the sites (as generate_sites does).
BoxSiteSet generate_box_sites(const Model& model, const SiteOptions& options);

// `iterations` Lloyd steps of the interior sites: each moves to the centroid of its Voronoi
// cell in the Delaunay metric, weighted by density^(5/3) (a centroidal tessellation's sites
// follow its weight to the power 3/5, so they follow the density), wrapped back into P through
// the identified faces and kept a third of a spacing from free faces. Throws what
// delaunay_across_seams throws.
void relax_box_sites(const BoxFaces& box, BoxSiteSet& sites, int iterations,
                     Triangulator triangulator = default_triangulator());

// Sliver removal by perturbation, as measured in R^4 (each tetrahedron of phi's image in its
// own 3-space, complex/quality.h): up to `rounds` times, every site of a tetrahedron whose
// smallest dihedral angle is below `min_angle` degrees, corners aside, moves `step` spacings
// in a random direction (within its free face or edge, for the sites on one; from `seed`, so
// reproducible), the seam triangulation is rebuilt, and each moved site whose worst incident
// angle got smaller moves back. With keep_minimum a round that leaves the smallest angle of
// all smaller is undone and ends the rounds (a site that did not move can lose by its
// neighbours' moves). `t` is the triangulation of sites.points on entry and on return.
// Returns the sites left moved. Throws what delaunay_across_seams throws.
std::int64_t perturb_slivers(const Model& model, BoxSiteSet& sites, SeamTriangulation& t, double min_angle,
                             int rounds, std::uint64_t seed, double step = 0.2, bool keep_minimum = false);

}  // namespace hs
