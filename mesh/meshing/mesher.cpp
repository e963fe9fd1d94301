// mesh_model in stages, one function each, in the order they run. Across the seams (a box):
//   generate_box_sites -> relax_box_sites -> delaunay_across_seams -> perturb_slivers
//   -> vertices, chord_error -> renumber -> glue by vertex ids -> normals, validate.
// Constrained (--seams constrained, or a P that is not a box):
//   sites -> tetrahedralize (TetGen) -> place_vertices (points of P to vertices in R^4)
//   -> oriented_tets -> renumber -> glue_identified_facets -> normals, validate.
#include "meshing/mesher.h"

#define TETLIBRARY
#include <tetgen.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "complex/gluing.h"
#include "complex/normals.h"
#include "meshing/box_sites.h"
#include "meshing/seam_delaunay.h"
#include "meshing/spatial_order.h"
#include "meshing/stage_timer.h"

namespace hs {

double MeshReport::total_seconds() const {
  double s = 0.0;
  for (const auto& st : stages) s += st.seconds;
  return s;
}

namespace {

double det3(const double* p0, const double* p1, const double* p2, const double* p3) {
  const double a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  const double b[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
  const double c[3] = {p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2]};
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// TetGen on the PLC of P: the sites, with the boundary triangles as facets (-pYMnzQ: no
// Steiner point on the boundary, neighbours wanted). Throws std::runtime_error on failure.
void tetrahedralize_sites(const SiteSet& sites, tetgenio& out) {
  const std::int32_t n_sites = static_cast<std::int32_t>(sites.points.size());
  tetgenio in;
  in.firstnumber = 0;
  in.numberofpoints = n_sites;
  in.pointlist = new REAL[3 * static_cast<std::size_t>(n_sites)];
  for (std::int32_t i = 0; i < n_sites; ++i)
    for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = sites.points[i][k];
  in.numberoffacets = static_cast<int>(sites.boundary_triangles.size());
  in.facetlist = new tetgenio::facet[in.numberoffacets];
  for (int f = 0; f < in.numberoffacets; ++f) {
    tetgenio::facet& F = in.facetlist[f];
    F.numberofpolygons = 1;
    F.polygonlist = new tetgenio::polygon[1];
    F.numberofholes = 0;
    F.holelist = nullptr;
    F.polygonlist[0].numberofvertices = 3;
    F.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) F.polygonlist[0].vertexlist[k] = sites.boundary_triangles[f][k];
  }
  char switches[] = "pYMnzQ";
  try {
    tetrahedralize(switches, &in, &out);
  } catch (int code) {
    throw std::runtime_error("TetGen failed with code " + std::to_string(code) +
                             (code == 1 ? " (out of memory)" : code == 3 ? " (self-intersecting boundary)" : ""));
  }
  if (out.numberoftetrahedra <= 0 || !out.neighborlist) throw std::runtime_error("TetGen produced no tetrahedra");
}

// Points of P -> vertices: identified sites share their class, a Steiner point is its own.
// Fills c's vertex arrays (position = phi(point), param = point) and returns point_vertex.
// Throws when a Steiner point lies on the boundary or phi maps identified points apart.
std::vector<std::int32_t> place_vertices(const Model& model, const SiteSet& sites, const tetgenio& out,
                                         TetComplex& c) {
  const std::int32_t n_sites = static_cast<std::int32_t>(sites.points.size());
  const std::int32_t n_points = out.numberofpoints;
  std::vector<std::int32_t> point_vertex(n_points);
  std::int32_t V = sites.num_classes;
  glm::dvec3 lo, hi;
  model.domain.bounding_box(lo, hi);
  const double scale = glm::length(hi - lo);
  for (std::int32_t p = 0; p < n_points; ++p) {
    if (p < n_sites) {
      point_vertex[p] = sites.point_class[p];
      continue;
    }
    const glm::dvec3 q(out.pointlist[3 * p], out.pointlist[3 * p + 1], out.pointlist[3 * p + 2]);
    if (model.domain.inside_distance(q) <= 1e-9 * scale)
      throw std::runtime_error("TetGen put a Steiner point on the boundary of P despite -Y");
    point_vertex[p] = V++;
  }
  c.position.assign(V, glm::vec4(0.0f));
  c.param.assign(V, glm::vec3(0.0f));
  std::vector<char> placed(V, 0);
  std::vector<glm::dvec4> image(V);
  for (std::int32_t p = 0; p < n_points; ++p) {
    const glm::dvec3 q(out.pointlist[3 * p], out.pointlist[3 * p + 1], out.pointlist[3 * p + 2]);
    const std::int32_t v = point_vertex[p];
    const glm::dvec4 x = model.phi->eval(q);
    if (!placed[v]) {
      placed[v] = 1;
      image[v] = x;
      c.param[v] = glm::vec3(q);
      c.position[v] = glm::vec4(x);
    } else if (glm::length(x - image[v]) > 1e-6 * (1.0 + glm::length(x))) {
      throw std::runtime_error("phi maps identified points of P to different points of R^4");
    }
  }
  return point_vertex;
}

// Tetrahedra, oriented positively in P: c.tet_vertices, and TetGen's point ids and neighbours
// following the same labels. Throws on a flat tetrahedron or one that joins two copies of an
// identified point (too coarse a mesh).
void oriented_tets(const Model& model, const SiteOptions& options, const tetgenio& out,
                   const std::vector<std::int32_t>& point_vertex, TetComplex& c,
                   std::vector<std::int32_t>& tet_points, std::vector<std::int32_t>& neighbours) {
  const std::int64_t T = out.numberoftetrahedra;
  tet_points.resize(4 * T);
  neighbours.resize(4 * T);
  c.tet_vertices.resize(4 * T);
  for (std::int64_t t = 0; t < T; ++t) {
    std::int32_t* pt = &tet_points[4 * t];
    std::int32_t* nb = &neighbours[4 * t];
    for (int i = 0; i < 4; ++i) {
      pt[i] = out.tetrahedronlist[4 * t + i];
      nb[i] = out.neighborlist[4 * t + i];
    }
    const double d = det3(&out.pointlist[3 * pt[0]], &out.pointlist[3 * pt[1]], &out.pointlist[3 * pt[2]],
                          &out.pointlist[3 * pt[3]]);
    if (d == 0.0) throw std::runtime_error("TetGen produced a flat tetrahedron");
    if (d < 0.0) {
      std::swap(pt[2], pt[3]);
      std::swap(nb[2], nb[3]);
    }
    for (int i = 0; i < 4; ++i) c.tet_vertices[4 * t + i] = point_vertex[pt[i]];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < i; ++j)
        if (c.tet_vertices[4 * t + i] == c.tet_vertices[4 * t + j])
          throw std::runtime_error(model.name + " with " + std::to_string(options.sites) +
                                   " sites is too coarse: a tetrahedron joins two copies of one "
                                   "identified point of P; use more --sites");
  }
}

// TetGen's own adjacency, then the identified facets of P: every boundary triangle must be a
// facet of TetGen's mesh, and each is glued to its partner's through the shared site ids.
void glue_identified_facets(TetComplex& c, const SiteSet& sites, const std::vector<std::int32_t>& tet_points,
                            const std::vector<std::int32_t>& neighbours) {
  const std::int64_t T = c.num_tets();
  glue_by_points(c, tet_points, neighbours);
  std::unordered_map<FacetKey, std::int64_t, FacetKeyHash> boundary;
  for (std::int64_t t = 0; t < T; ++t)
    for (int i = 0; i < 4; ++i) {
      if (neighbours[4 * t + i] >= 0) continue;
      std::int32_t f[3], n = 0;
      for (int j = 0; j < 4; ++j)
        if (j != i) f[n++] = tet_points[4 * t + j];
      boundary.emplace(sorted_facet_key(f[0], f[1], f[2]), 4 * t + i);
    }
  if (boundary.size() != sites.boundary_triangles.size())
    throw std::runtime_error("TetGen's boundary has " + std::to_string(boundary.size()) +
                             " triangles, P's triangulated boundary " +
                             std::to_string(sites.boundary_triangles.size()));
  auto find_facet = [&](std::size_t k) {
    const auto& tri = sites.boundary_triangles[k];
    auto it = boundary.find(sorted_facet_key(tri[0], tri[1], tri[2]));
    if (it == boundary.end())
      throw std::runtime_error("TetGen did not keep boundary triangle " + std::to_string(k) +
                               ": identified facets are not congruent in the mesh");
    return it->second;
  };
  for (std::size_t k = 0; k < sites.boundary_triangles.size(); ++k) {
    const std::int32_t partner = sites.partner[k];
    const std::int64_t fa = find_facet(k);
    if (partner < 0 || static_cast<std::size_t>(partner) < k) continue;
    const std::int64_t fb = find_facet(static_cast<std::size_t>(partner));
    const std::int32_t ta = static_cast<std::int32_t>(fa / 4), tb = static_cast<std::int32_t>(fb / 4);
    const int ia = static_cast<int>(fa % 4), ib = static_cast<int>(fb % 4);
    int img[4];
    img[ia] = ib;
    for (int j = 0; j < 3; ++j) {
      auto label = [&](std::int64_t t, std::int32_t point) {
        for (int m = 0; m < 4; ++m)
          if (tet_points[4 * t + m] == point) return m;
        throw std::logic_error("boundary point not in its tetrahedron");
      };
      img[label(ta, sites.boundary_triangles[k][j])] = label(tb, sites.boundary_triangles[partner][j]);
    }
    glue_facets(c, ta, ia, tb, ib, Perm(img[0], img[1], img[2], img[3]));
  }
}

// phi's derivatives give every vertex its exact 4-normal: better than the averages on a coarse,
// anisotropic mesh (docs/DESIGN.md, "Colours"). Where the manifold is orientable (its
// tetrahedra all positive in P) they are oriented like the tetrahedra; where it is not they
// are normal lines, a sign per vertex from its point of P, which the slice aligns edge by edge.
void set_exact_normals(const Model& model, TetComplex& c) {
  for (std::size_t v = 0; v < c.position.size(); ++v) {
    glm::dvec4 d1[3], d2[3][3];
    model.phi->derivatives(glm::dvec3(c.param[v]), d1, d2);
    const glm::dvec4 n = tet_normal4(glm::dvec4(0.0), d1[0], d1[1], d1[2]);
    const double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) throw std::runtime_error("phi is singular at a vertex: no 4-normal");
    c.normal4[v] = glm::vec4(n / len);
  }
  c.exact_normals = true;
}

// The refusal of a mesh too coarse for its gluing, with the model and site count.
[[noreturn]] void too_coarse(const Model& model, const SiteOptions& options, const std::string& why) {
  throw std::runtime_error(model.name + " with " + std::to_string(options.sites) + " sites is too coarse: " + why +
                           "; use more --sites");
}

// The sites' count and kinds into the report (SiteSet and BoxSiteSet name them alike).
template <class Sites>
void report_site_kinds(MeshReport* report, const Sites& sites) {
  if (!report) return;
  report->sites = static_cast<std::int64_t>(sites.points.size());
  report->corners = sites.corners;
  report->on_edges = sites.on_edges;
  report->on_facets = sites.on_facets;
  report->interior = sites.interior;
}

// The chord-error estimate (MeshReport::chord_error) over the tetrahedra's edges, their ends
// where each tetrahedron has them (corners across a seam lie in copies of P).
double chord_error(const Model& model, const BoxFaces& box, const std::vector<glm::dvec3>& sites,
                   const SeamTriangulation& tri, const TetComplex& c) {
  const std::int64_t T = c.num_tets();
  const std::int64_t stride = std::max<std::int64_t>(1, 6 * T / 200000);
  double worst = 0.0;
  for (std::int64_t t = 0; t < T; t += stride)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const glm::dvec3 mid = 0.5 * (tri.corner(box, sites, t, i) + tri.corner(box, sites, t, j));
        const glm::dvec4 chord = 0.5 * (glm::dvec4(c.position[c.tet_vertices[4 * t + i]]) +
                                        glm::dvec4(c.position[c.tet_vertices[4 * t + j]]));
        worst = std::max(worst, glm::length(model.phi->eval(mid) - chord));
      }
  return worst;
}

// mesh_model for a box, across its seams: sites, relaxation, the seam triangulation, vertices.
TetComplex mesh_across_seams(const Model& model, const SiteOptions& options, MeshReport* report,
                             detail::StageTimer& timer, const ProgressFn& progress) {
  const BoxFaces& box = *model.domain.box;
  timer.start("sites", std::to_string(options.sites) + " sites by " +
                           (options.density == SiteDensity::Image ? "image" : "paper") + " density, seed " +
                           std::to_string(options.seed));
  BoxSiteSet sites = generate_box_sites(model, options);
  const int relax = default_relax(options), sliver_rounds = default_sliver_rounds(options);
  SeamOptions seam;
  seam.scale = sites.sizing.scale;
  seam.triangulator = options.triangulator;
  SeamTriangulation tri;
  try {
    if (relax > 0) {
      timer.start("relax", std::to_string(relax) + " Lloyd iterations, " + std::to_string(sites.points.size()) + " sites");
      ProgressTicker ticker(progress, "relax", 1.6e-5 * relax * double(sites.points.size()));
      relax_box_sites(box, sites, relax, options.triangulator);
    }
    timer.start("delaunay", std::to_string(sites.points.size()) + " sites and their copies across the seams");
    ProgressTicker ticker(progress, "delaunay", 1.2e-5 * double(sites.points.size()));
    tri = delaunay_across_seams(box, sites.points, seam);
    if (sliver_rounds > 0) {
      timer.start("slivers", "perturbing the sites of tetrahedra under " + std::to_string(int(options.sliver_angle)) +
                                 " degrees in R^4");
      // Two passes: the tetrahedra under sliver_angle, a fifth of a spacing at a time; then those
      // still under 4 degrees, with moves half as long again and the smallest angle kept.
      const std::int64_t moved =
          perturb_slivers(model, sites, tri, options.sliver_angle, sliver_rounds, options.seed) +
          perturb_slivers(model, sites, tri, kSliverFloorAngle, sliver_rounds, options.seed + 1, 0.3, true);
      if (report) report->sliver_sites_moved = moved;
    }
  } catch (const TooCoarseForSeams& e) {
    too_coarse(model, options, e.what());
  }
  report_site_kinds(report, sites);
  if (report) {
    report->seams = "delaunay";
    report->seam_copies = tri.copies;
    report->relaxed = sites.relaxed;
    for (int k = 0; k < 3; ++k) report->metric_scale[k] = sites.sizing.scale[k];
  }
  timer.start("vertices", std::to_string(tri.tets.size() / 4) + " tetrahedra");
  TetComplex c;
  c.provenance = mesh_provenance(model, options);
  c.position.resize(sites.points.size());
  c.param.resize(sites.points.size());
  for (std::size_t v = 0; v < sites.points.size(); ++v) {
    c.position[v] = glm::vec4(model.phi->eval(sites.points[v]));
    c.param[v] = glm::vec3(sites.points[v]);
  }
  c.tet_vertices = tri.tets;
  if (report) report->chord_error = chord_error(model, box, sites.points, tri, c);
  tri = SeamTriangulation();
  timer.start("renumber");
  renumber_for_locality(c);
  timer.start("glue");
  try {
    glue_by_points(c, c.tet_vertices, neighbours_by_points(c.tet_vertices));
  } catch (const GluingError& e) {
    too_coarse(model, options, std::string("the seams make a facet of three tetrahedra (") + e.what() + ")");
  }
  return c;
}

// mesh_model with the identified faces constrained: sites on every face, TetGen on the PLC,
// the identified facets glued after.
TetComplex mesh_constrained(const Model& model, const SiteOptions& options, MeshReport* report,
                            detail::StageTimer& timer, const ProgressFn& progress) {
  timer.start("sites", std::to_string(options.sites) + " sites by curvature, seed " + std::to_string(options.seed));
  const SiteSet sites = generate_sites(model, options);
  report_site_kinds(report, sites);
  if (report) report->boundary_triangles = static_cast<std::int64_t>(sites.boundary_triangles.size());

  timer.start("tetgen", std::to_string(sites.points.size()) + " points, " +
                            std::to_string(sites.boundary_triangles.size()) + " boundary triangles");
  tetgenio out;
  {
    // TetGen says nothing for seconds on large inputs: a line a second with an estimate
    // (measured here: about 22 microseconds per site, 2,000 to 800,000 sites).
    ProgressTicker ticker(progress, "tetgen", 2.2e-5 * double(sites.points.size()));
    tetrahedralize_sites(sites, out);
  }

  timer.start("vertices", std::to_string(out.numberoftetrahedra) + " tetrahedra");
  if (report) report->steiner_points = out.numberofpoints - static_cast<std::int64_t>(sites.points.size());
  TetComplex c;
  c.provenance = mesh_provenance(model, options);
  const std::vector<std::int32_t> point_vertex = place_vertices(model, sites, out, c);
  std::vector<std::int32_t> tet_points, neighbours;
  oriented_tets(model, options, out, point_vertex, c, tet_points, neighbours);

  timer.start("renumber");
  std::vector<std::int64_t> order;
  renumber_for_locality(c, {&tet_points, &neighbours}, &order);
  std::vector<std::int32_t> new_tet(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) new_tet[order[k]] = static_cast<std::int32_t>(k);
  for (auto& u : neighbours)
    if (u >= 0) u = new_tet[u];

  timer.start("glue");
  glue_identified_facets(c, sites, tet_points, neighbours);
  return c;
}

}  // namespace

std::string mesh_provenance(const Model& model, const SiteOptions& options) {
  std::string p = model.describe() + " sites=" + std::to_string(options.sites) + " seed=" + std::to_string(options.seed) +
                  " density=" + (options.density == SiteDensity::Image ? "image" : "paper");
  if (options.seams == Seams::Delaunay && model.domain.box)
    return p + " seams=delaunay relax=" + std::to_string(default_relax(options)) +
           " slivers=" + std::to_string(default_sliver_rounds(options)) +
           (options.triangulator == default_triangulator() ? "" : " triangulator=" + triangulator_name(options.triangulator));
  return p + " seams=constrained";
}

TetComplex mesh_model(const Model& model, const SiteOptions& options, MeshReport* report,
                      const ProgressFn& progress) {
  detail::StageTimer timer(report, progress);
  TetComplex c = options.seams == Seams::Delaunay && model.domain.box
                     ? mesh_across_seams(model, options, report, timer, progress)
                     : mesh_constrained(model, options, report, timer, progress);
  try {
    detail::finish_complex(c, timer, report);
  } catch (const std::runtime_error& e) {
    // At a few hundred sites the identifications can make two facets of one vertex triple.
    if (std::string(e.what()).find("simplicial") == std::string::npos) throw;
    too_coarse(model, options, std::string(e.what()).substr(std::string(e.what()).find(": ") + 2));
  }
  set_exact_normals(model, c);
  return c;
}

}  // namespace hs
