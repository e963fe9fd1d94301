// Sites by curvature (Laszlo 1990, Sections 3.1-3.2): where the mesher puts the vertices.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "meshing/curvature.h"
#include "meshing/delaunay3d.h"
#include "meshing/model.h"

namespace hs {

// How many sites a region of P gets: spaced in the image's average metric so that every edge
// strays about as far from phi(P) (the default; meshing/box_sites.h), or by the curvature per
// unit volume of P (the paper's way, Section 3.2).
enum class SiteDensity { Image, Paper };

// How the identified faces of a box are meshed: Delaunay across them (copies of the sites
// through the pairings, meshing/seam_delaunay.h), or constrained, each face pair triangulated
// in 2D first and the faces glued after TetGen (the method before the seams; any P).
enum class Seams { Delaunay, Constrained };

// Boundary site densities that give boundary triangles and edge pieces about as long as the
// interior Delaunay edges: for Poisson points the mean Delaunay edge is about 1.24 rho^(-1/3)
// in 3D and 1.13 sigma^(-1/2) in 2D, so sigma = 0.83 rho^(2/3) per area and 0.81 rho^(1/3)
// per length (rho the interior density). Both site generators use them.
constexpr double kFacetFactor = 0.83;
constexpr double kEdgeFactor = 0.81;

struct SiteOptions {
  std::int64_t sites = 6500;  // sites in P, identified boundary copies counted separately
  std::uint64_t seed = 1;
  SiteDensity density = SiteDensity::Image;
  Seams seams = Seams::Delaunay;
  // Lloyd iterations (centroidal Voronoi relaxation in the Delaunay metric) of the interior
  // sites; -1: default_relax.
  int relax = -1;
  // Sliver removal (Seams::Delaunay): rounds of perturb_slivers (meshing/box_sites.h) on the
  // sites of tetrahedra whose smallest dihedral angle in R^4 is below sliver_angle degrees;
  // -1: default_sliver_rounds.
  int sliver_rounds = -1;
  double sliver_angle = 10.0;  // a second pass of as many rounds takes what is left under kSliverFloorAngle
  CurvatureMeasure measure = CurvatureMeasure::MaxPrincipal;
  int lattice = 0;  // lattice nodes per axis; 0 chooses cbrt(sites / 2) within [8, 64]
  // Density floor: a node's sample is raised to at least this fraction of the mean sample, so
  // flat regions (zero curvature) still get about a quarter of the average site density.
  double floor_fraction = 0.25;
  // The seams' Delaunay step (Seams::Delaunay): every Lloyd iteration and sliver round too.
  Triangulator triangulator = default_triangulator();
};

// Each iteration and each round costs a Delaunay triangulation or two (1.5 s at 150,000 sites
// here, 7.5 s at 800,000), so the defaults shrink past 50,000 sites, where the edges are short
// anyway: relax 4
// (Image; 0 for Paper, whose sites are Monte Carlo) and 3 sliver rounds up to 50,000 sites, 1
// and 0 above. An explicit value (>= 0) is kept.
constexpr std::int64_t kLargeMeshSites = 50000;
constexpr double kSliverFloorAngle = 4.0;
int default_relax(const SiteOptions& o);
int default_sliver_rounds(const SiteOptions& o);

// Curvature samples at the centres of a regular lattice of cells over P's bounding box, after
// the floor; cells whose centre is outside P hold 0.
struct CurvatureField {
  glm::dvec3 lo{0.0}, cell{1.0};
  int n = 0;  // cells per axis
  std::vector<double> sample;
  double at(const glm::dvec3& p) const;  // the sample of the cell containing p (clamped)
  double integral() const;               // sum of sample * cell volume
};

CurvatureField sample_curvature(const Model& model, CurvatureMeasure measure, int n,
                                double floor_fraction);

struct SiteSet {
  std::vector<glm::dvec3> points;  // every site of P; identified copies are separate points
  std::vector<std::int32_t> point_class;  // identified points share a class (a vertex)
  std::int32_t num_classes = 0;
  // Boundary of P as triangles of point indices. Triangle partner[k] (or -1 on a facet that is
  // not identified) is the image of triangle k under the facet identification, corner by
  // corner, so identified facets carry congruent triangulations.
  std::vector<std::array<std::int32_t, 3>> boundary_triangles;
  std::vector<std::int32_t> partner;
  std::int64_t corners = 0, on_edges = 0, on_facets = 0, interior = 0;  // points of each kind
  CurvatureField field;
};

// Sites in P with density proportional to the (floored) curvature sample (options.density:
// size_sites where P is a box, else the paper's sample_curvature): interior sites by
// the Monte Carlo method over the lattice's cumulative distribution; sites at every corner of
// P; sites along its edges (density^(1/3) per length, jittered quantiles) and on its facets
// (density^(2/3) per area, rejection sampling), matched across identifications by the same
// convex-combination coefficients. Reproducible bit for bit for a seed. Throws
// std::invalid_argument for fewer than 8 requested sites or a malformed model, and
// std::runtime_error if a matched facet triangulation is not congruent.
SiteSet generate_sites(const Model& model, const SiteOptions& options);

// Throws std::invalid_argument saying that `sites` is too few for P: its corners, edges and
// faces would take about `boundary` sites (naming a thin axis and the count that would fit).
[[noreturn]] void refuse_unresolvable(const PolyhedralModel& P, double boundary, std::int64_t sites);

}  // namespace hs
