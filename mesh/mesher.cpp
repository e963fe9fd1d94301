#include "mesher.h"

#define TETLIBRARY
#include <tetgen.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "spatial_order.h"
#include "validate.h"

namespace hs {

double MeshReport::total_seconds() const {
  double s = 0.0;
  for (const auto& st : stages) s += st.seconds;
  return s;
}

namespace {

class StageTimer {
 public:
  StageTimer(MeshReport* r, const ProgressFn& p) : report_(r), progress_(p) {}
  void start(const std::string& name, const std::string& detail = "") {
    stop();
    name_ = name;
    t0_ = std::chrono::steady_clock::now();
    if (progress_) progress_(detail.empty() ? name : name + ": " + detail);
  }
  void stop() {
    if (name_.empty()) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    if (report_) report_->stages.push_back({name_, s});
    name_.clear();
  }
  ~StageTimer() { stop(); }

 private:
  MeshReport* report_;
  ProgressFn progress_;
  std::string name_;
  std::chrono::steady_clock::time_point t0_;
};

double det3(const double* p0, const double* p1, const double* p2, const double* p3) {
  const double a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  const double b[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
  const double c[3] = {p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2]};
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

void finish(TetComplex& c, StageTimer& timer, MeshReport* report) {
  timer.start("normals");
  compute_vertex_normals(c);
  timer.start("validate", std::to_string(c.num_tets()) + " tetrahedra");
  const Validation v = validate(c);
  if (!v.ok) throw std::runtime_error("the meshed complex is invalid: " + v.error);
  if (report) report->topology = v.topology;
  timer.stop();
}

}  // namespace

void renumber_for_locality(TetComplex& c, std::vector<std::vector<std::int32_t>*> tet_payload,
                           std::vector<std::int64_t>* tet_order) {
  std::vector<glm::dvec4> pos(c.position.begin(), c.position.end());
  const std::vector<std::int32_t> new_id = hilbert_vertex_order(pos);
  const std::size_t V = pos.size();
  std::vector<glm::vec4> position(V), normal4(c.normal4.empty() ? 0 : V);
  std::vector<glm::vec3> param(c.param.empty() ? 0 : V);
  for (std::size_t v = 0; v < V; ++v) {
    position[new_id[v]] = c.position[v];
    if (!param.empty()) param[new_id[v]] = c.param[v];
    if (!normal4.empty()) normal4[new_id[v]] = c.normal4[v];
  }
  c.position = std::move(position);
  c.param = std::move(param);
  c.normal4 = std::move(normal4);
  for (auto& v : c.tet_vertices) v = new_id[v];
  const std::vector<std::int64_t> order = tet_order_by_vertices(c.tet_vertices);
  auto permute = [&](std::vector<std::int32_t>& a) {
    std::vector<std::int32_t> b(a.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      for (int i = 0; i < 4; ++i) b[4 * k + i] = a[4 * order[k] + i];
    a = std::move(b);
  };
  permute(c.tet_vertices);
  for (auto* p : tet_payload) permute(*p);
  if (tet_order) *tet_order = order;
}

TetComplex mesh_model(const Model& model, const SiteOptions& options, MeshReport* report,
                      const ProgressFn& progress) {
  StageTimer timer(report, progress);
  timer.start("sites", std::to_string(options.sites) + " sites by curvature, seed " +
                           std::to_string(options.seed));
  const SiteSet sites = generate_sites(model, options);
  const std::int32_t n_sites = static_cast<std::int32_t>(sites.points.size());
  if (report) {
    report->sites = n_sites;
    report->corners = sites.corners;
    report->on_edges = sites.on_edges;
    report->on_facets = sites.on_facets;
    report->interior = sites.interior;
    report->boundary_triangles = static_cast<std::int64_t>(sites.boundary_triangles.size());
  }

  timer.start("tetgen", std::to_string(n_sites) + " points, " +
                            std::to_string(sites.boundary_triangles.size()) + " boundary triangles");
  tetgenio in, out;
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
  if (out.numberoftetrahedra <= 0 || !out.neighborlist)
    throw std::runtime_error("TetGen produced no tetrahedra");

  timer.start("vertices", std::to_string(out.numberoftetrahedra) + " tetrahedra");
  const std::int32_t n_points = out.numberofpoints;
  const std::int64_t T = out.numberoftetrahedra;
  if (report) report->steiner_points = n_points - n_sites;
  // Points of P -> vertices: identified sites share their class; a Steiner point is its own.
  std::vector<std::int32_t> point_vertex(n_points);
  std::int32_t V = sites.num_classes;
  glm::dvec3 lo, hi;
  model.domain.bounding_box(lo, hi);
  const double scale = glm::length(hi - lo);
  for (std::int32_t p = 0; p < n_points; ++p) {
    if (p < n_sites) { point_vertex[p] = sites.point_class[p]; continue; }
    const glm::dvec3 q(out.pointlist[3 * p], out.pointlist[3 * p + 1], out.pointlist[3 * p + 2]);
    if (model.domain.inside_distance(q) <= 1e-9 * scale)
      throw std::runtime_error("TetGen put a Steiner point on the boundary of P despite -Y");
    point_vertex[p] = V++;
  }
  TetComplex c;
  c.provenance = model.describe() + " sites=" + std::to_string(options.sites) +
                 " seed=" + std::to_string(options.seed);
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
  // Tetrahedra, oriented positively in P; points and neighbours follow the labels.
  std::vector<std::int32_t> tet_points(4 * T), neighbours(4 * T);
  c.tet_vertices.resize(4 * T);
  for (std::int64_t t = 0; t < T; ++t) {
    std::int32_t* pt = &tet_points[4 * t];
    std::int32_t* nb = &neighbours[4 * t];
    for (int i = 0; i < 4; ++i) {
      pt[i] = out.tetrahedronlist[4 * t + i];
      nb[i] = out.neighborlist[4 * t + i];
    }
    const double d = det3(&out.pointlist[3 * pt[0]], &out.pointlist[3 * pt[1]],
                          &out.pointlist[3 * pt[2]], &out.pointlist[3 * pt[3]]);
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
  timer.start("renumber");
  std::vector<std::int64_t> order;
  renumber_for_locality(c, {&tet_points, &neighbours}, &order);
  std::vector<std::int32_t> new_tet(T);
  for (std::int64_t k = 0; k < T; ++k) new_tet[order[k]] = static_cast<std::int32_t>(k);
  for (auto& u : neighbours)
    if (u >= 0) u = new_tet[u];

  timer.start("glue");
  glue_by_points(c, tet_points, neighbours);
  // Identified facets: every boundary triangle of P must be a facet of TetGen's mesh.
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
  finish(c, timer, report);
  return c;
}

TetComplex make_sphere3(int level, MeshReport* report, const ProgressFn& progress) {
  if (level < 0 || level > 6)
    throw std::invalid_argument("sphere3: --level must be between 0 and 6, got " + std::to_string(level));
  StageTimer timer(report, progress);
  timer.start("subdivide", "16-cell boundary, level " + std::to_string(level));
  std::vector<glm::dvec4> pos;
  for (int axis = 0; axis < 4; ++axis)
    for (int sign = 0; sign < 2; ++sign) {
      glm::dvec4 p(0.0);
      p[axis] = sign ? -1.0 : 1.0;
      pos.push_back(p);
    }
  std::vector<std::int32_t> tets;
  for (int s = 0; s < 16; ++s)
    for (int axis = 0; axis < 4; ++axis) tets.push_back(2 * axis + ((s >> axis) & 1));
  for (int l = 0; l < level; ++l) {
    std::unordered_map<std::uint64_t, std::int32_t> midpoint;
    auto mid = [&](std::int32_t a, std::int32_t b) {
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      const glm::dvec4 m = pos[a] + pos[b];
      pos.push_back(m / std::sqrt(glm::dot(m, m)));
      const std::int32_t id = static_cast<std::int32_t>(pos.size() - 1);
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<std::int32_t> next;
    next.reserve(tets.size() * 8);
    for (std::size_t t = 0; t < tets.size() / 4; ++t) {
      const std::int32_t v0 = tets[4 * t], v1 = tets[4 * t + 1], v2 = tets[4 * t + 2], v3 = tets[4 * t + 3];
      const std::int32_t m01 = mid(v0, v1), m02 = mid(v0, v2), m03 = mid(v0, v3), m12 = mid(v1, v2),
                         m13 = mid(v1, v3), m23 = mid(v2, v3);
      // Four corner tetrahedra and the octahedron split along the diagonal m02-m13.
      const std::int32_t children[8][4] = {{v0, m01, m02, m03}, {m01, v1, m12, m13},
                                            {m02, m12, v2, m23}, {m03, m13, m23, v3},
                                            {m01, m02, m03, m13}, {m01, m02, m12, m13},
                                            {m02, m03, m13, m23}, {m02, m12, m13, m23}};
      for (const auto& ch : children) next.insert(next.end(), ch, ch + 4);
    }
    tets = std::move(next);
  }
  TetComplex c;
  c.provenance = "sphere3 level=" + std::to_string(level);
  c.position.assign(pos.begin(), pos.end());
  c.tet_vertices = std::move(tets);
  timer.start("renumber");
  renumber_for_locality(c);
  timer.start("orient", std::to_string(c.num_tets()) + " tetrahedra");
  glue_by_points(c, c.tet_vertices, neighbours_by_points(c.tet_vertices));
  orient_by_search(c);
  // Outward 4-normals: the BFS fixes orientation up to one global sign.
  const std::int32_t* v = &c.tet_vertices[0];
  const glm::dvec4 x0(c.position[v[0]]), x1(c.position[v[1]]), x2(c.position[v[2]]), x3(c.position[v[3]]);
  if (glm::dot(tet_normal4(x0, x1, x2, x3), x0 + x1 + x2 + x3) < 0.0) {
    for (std::int64_t t = 0; t < c.num_tets(); ++t) std::swap(c.tet_vertices[4 * t + 2], c.tet_vertices[4 * t + 3]);
    glue_by_points(c, c.tet_vertices, neighbours_by_points(c.tet_vertices));
  }
  finish(c, timer, report);
  if (report) report->sites = c.num_vertices();
  return c;
}

}  // namespace hs
