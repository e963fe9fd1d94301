#include "import/import.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "files/atomic_file.h"
#include "complex/gluing.h"
#include "complex/normals.h"
#include "meshing/spatial_order.h"
#include "meshing/stage_timer.h"

namespace hs {

namespace {

std::string number(double x) {
  std::ostringstream s;
  s.precision(9);
  s << x;
  return s.str();
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// "cells 3, 17, 20 and 5 more"
std::string listed(const std::string& what, const std::vector<std::int64_t>& ids, std::int64_t total) {
  std::string s = what + " ";
  for (std::size_t k = 0; k < ids.size(); ++k) s += (k ? ", " : "") + std::to_string(ids[k]);
  if (total > static_cast<std::int64_t>(ids.size())) s += " and " + std::to_string(total - static_cast<std::int64_t>(ids.size())) + " more";
  return s;
}

// Single precision holds every coordinate the engine uses.
constexpr double kMaxCoordinate = 1e30;

void check_options(const ImportOptions& o) {
  const bool graph = !o.field.empty();
  if (graph == !o.position4.empty())
    throw std::invalid_argument("import: give either --field NAME (an isosurface graph) or --position4 (an immersion)");
  if (graph && (!std::isfinite(o.field_scale) || o.field_scale == 0.0 || std::fabs(o.field_scale) > kMaxCoordinate))
    throw std::invalid_argument("--field-scale must be finite and nonzero, got " + number(o.field_scale));
  if (!graph && o.position4.size() != 1 && o.position4.size() != 4)
    throw std::invalid_argument("--position4 takes one 4-component array or four 1-component arrays, got " +
                                std::to_string(o.position4.size()) + " names");
  if (graph && o.field.size() > 4096) throw std::invalid_argument("--field: a name of more than 4096 bytes");
}

// The file's cell number of tetrahedron t (its index when the reader kept no ids).
std::int64_t file_cell_of(const TetMesh& mesh, std::int64_t t) { return mesh.cell_ids.empty() ? t : mesh.cell_ids[t]; }

// Point ids in range and distinct within each cell; the points that are used: new_id[old]
// (-1 for a point of no tetrahedron) and used[new] = old, in file order.
struct UsedPoints {
  std::vector<std::int32_t> new_id;
  std::vector<std::int64_t> used;
};
UsedPoints used_points(const TetMesh& mesh) {
  const std::int64_t P = static_cast<std::int64_t>(mesh.points.size()), T = mesh.num_tets();
  UsedPoints u;
  u.new_id.assign(P, -1);
  for (std::int64_t t = 0; t < T; ++t) {
    const std::int64_t* v = &mesh.tets[4 * t];
    for (int i = 0; i < 4; ++i) {
      if (v[i] < 0 || v[i] >= P)
        throw FileError(mesh.file, "cell " + std::to_string(file_cell_of(mesh, t)) + ": point id " +
                                       std::to_string(v[i]) + " out of range (" + std::to_string(P) + " points)");
      for (int j = 0; j < i; ++j)
        if (v[i] == v[j])
          throw FileError(mesh.file, "cell " + std::to_string(file_cell_of(mesh, t)) + ": point " +
                                         std::to_string(v[i]) + " appears twice (a degenerate tetrahedron)");
      u.new_id[v[i]] = 0;
    }
  }
  for (std::int64_t p = 0; p < P; ++p)
    if (u.new_id[p] == 0) {
      u.new_id[p] = static_cast<std::int32_t>(u.used.size());
      u.used.push_back(p);
    }
  return u;
}

// The point array `name` with `components` per point, for `option`.
const PointArray& need_array(const TetMesh& mesh, const std::string& name, int components, const std::string& option) {
  const std::string& file = mesh.file;
  const std::int64_t P = static_cast<std::int64_t>(mesh.points.size());
  const PointArray* a = mesh.array(name);
  if (!a) throw FileError(file, "no point array '" + name + "' for " + option + " (point arrays: " + mesh.array_names() + ")");
  if (a->components != components)
    throw FileError(file, "point array '" + name + "' has " + std::to_string(a->components) + " components; " + option +
                              " needs " + std::to_string(components));
  if (static_cast<std::int64_t>(a->values.size()) != P * components)
    throw FileError(file, "point array '" + name + "' has " + std::to_string(a->values.size() / components) +
                              " values for " + std::to_string(P) + " points");
  return *a;
}

void check_value(const std::string& file, double x, const std::string& what, std::int64_t p) {
  if (!std::isfinite(x) || std::fabs(x) > kMaxCoordinate)
    throw FileError(file, what + " at point " + std::to_string(p) + " is " + number(x) +
                              (std::isfinite(x) ? ", beyond single precision" : " (missing or not a finite number)"));
}

// The used points in R^4: the graph (x, y, z, K f), or the immersion's 4-positions.
std::vector<glm::dvec4> positions(const TetMesh& mesh, const ImportOptions& o, const std::vector<std::int64_t>& used) {
  const std::string& file = mesh.file;
  std::vector<glm::dvec4> pos(used.size());
  if (o.field.empty()) {
    std::vector<const PointArray*> arrays;
    for (const auto& name : o.position4)
      arrays.push_back(&need_array(mesh, name, o.position4.size() == 1 ? 4 : 1, "--position4"));
    for (std::size_t k = 0; k < used.size(); ++k) {
      const std::int64_t p = used[k];
      for (int a = 0; a < 4; ++a) {
        const double x = arrays.size() == 1 ? arrays[0]->values[4 * p + a] : arrays[a]->values[p];
        check_value(file, x, "point array '" + (arrays.size() == 1 ? o.position4[0] : o.position4[a]) + "'", p);
        pos[k][a] = x;
      }
    }
    return pos;
  }
  const PointArray& f = need_array(mesh, o.field, 1, "--field");
  // K times the field's range must be a normal single-precision number: below, every w would
  // round to one value (every isosurface empty, T = w / K infinite).
  double f_lo = std::numeric_limits<double>::infinity(), f_hi = -f_lo;
  for (const std::int64_t p : used)
    if (std::isfinite(f.values[p])) f_lo = std::min(f_lo, f.values[p]), f_hi = std::max(f_hi, f.values[p]);
  const double spread = std::fabs(o.field_scale) * (f_hi - f_lo);
  if (f_hi > f_lo && !(spread >= std::numeric_limits<float>::min() && spread <= std::numeric_limits<float>::max()))
    throw std::invalid_argument("--field-scale " + number(o.field_scale) + ": K times the range of '" + o.field + "' (" +
                                number(f_hi - f_lo) + ") is " + number(spread) +
                                ", not a normal single-precision number: the heights w = K f would not be told apart");
  for (std::size_t k = 0; k < used.size(); ++k) {
    const std::int64_t p = used[k];
    const glm::dvec3& x = mesh.points[p];
    for (int a = 0; a < 3; ++a) check_value(file, x[a], "the coordinates", p);
    check_value(file, f.values[p], "point array '" + o.field + "'", p);
    check_value(file, o.field_scale * f.values[p], "point array '" + o.field + "' times --field-scale", p);
    pos[k] = glm::dvec4(x, o.field_scale * f.values[p]);
  }
  return pos;
}

// Distinct points at one place: the mesh is not conforming there (the graph's place is the
// mesh's point in R^3; the immersion's its point in R^4). Reported, never merged.
std::int64_t coincident_points(const TetMesh& mesh, const std::vector<std::int64_t>& used,
                               const std::vector<glm::dvec4>& pos, bool graph) {
  std::vector<std::int32_t> by_place(used.size());
  std::iota(by_place.begin(), by_place.end(), 0);
  auto place = [&](std::int32_t k) { return graph ? glm::dvec4(mesh.points[used[k]], 0.0) : pos[k]; };
  auto less = [&](std::int32_t a, std::int32_t b) {
    const glm::dvec4 x = place(a), y = place(b);
    for (int i = 0; i < 4; ++i)
      if (x[i] != y[i]) return x[i] < y[i];
    return false;
  };
  std::sort(by_place.begin(), by_place.end(), less);
  std::int64_t coincident = 0;
  for (std::size_t k = 1; k < by_place.size(); ++k)
    if (!less(by_place[k - 1], by_place[k])) ++coincident;
  return coincident;
}

// A graph's tetrahedra by their 3-volume: zero refused (naming the cells), negative
// reoriented. Returns how many were reoriented.
std::int64_t orient_graph_tets(TetComplex& c, const TetMesh& mesh, const std::vector<std::int64_t>& used) {
  const std::int64_t T = mesh.num_tets();
  std::vector<std::int64_t> degenerate;
  std::int64_t degenerate_count = 0, reoriented = 0;
  for (std::int64_t t = 0; t < T; ++t) {
    std::int32_t* v = &c.tet_vertices[4 * t];
    const glm::dvec3 x0 = mesh.points[used[v[0]]];
    const glm::dvec3 e1 = mesh.points[used[v[1]]] - x0, e2 = mesh.points[used[v[2]]] - x0, e3 = mesh.points[used[v[3]]] - x0;
    const double det = glm::dot(e1, glm::cross(e2, e3));
    // Zero volume relative to the tetrahedron's own size: below 1e-12 of a cube on its longest
    // edge there is no orientation double precision can trust.
    const double l = std::max({glm::length(e1), glm::length(e2), glm::length(e3), glm::length(e2 - e1),
                               glm::length(e3 - e1), glm::length(e3 - e2)});
    if (!(std::fabs(det) > 1e-12 * l * l * l)) {
      if (degenerate.size() < 5) degenerate.push_back(file_cell_of(mesh, t));
      ++degenerate_count;
    } else if (det < 0) {
      std::swap(v[2], v[3]);
      ++reoriented;
    }
  }
  if (degenerate_count > 0)
    throw FileError(mesh.file, std::to_string(degenerate_count) + " degenerate tetrahedra (zero volume): " +
                                   listed(degenerate_count == 1 ? "cell" : "cells", degenerate, degenerate_count));
  return reoriented;
}

std::string provenance_of(const std::string& file, const ImportOptions& o) {
  if (!o.field.empty()) return "import " + base_name(file) + " field=" + o.field + " scale=" + number(o.field_scale);
  std::string names;
  for (const auto& n : o.position4) names += (names.empty() ? "" : ",") + n;
  return "import " + base_name(file) + " position4=" + names;
}

}  // namespace

TetComplex complex_from_mesh(const TetMesh& mesh, const ImportOptions& o, ImportReport* report,
                             const ImportProgress& progress) {
  const std::string& file = mesh.file;
  const bool graph = !o.field.empty();
  check_options(o);
  detail::StageTimer stages(report ? &report->stages : nullptr, progress);
  stages.start("check", std::to_string(mesh.num_tets()) + " tetrahedra, " + std::to_string(mesh.points.size()) + " points");
  const std::int64_t P = static_cast<std::int64_t>(mesh.points.size()), T = mesh.num_tets();
  if (T > (std::int64_t(1) << 29) || P > std::numeric_limits<std::int32_t>::max())
    throw FileError(file, std::to_string(T) + " tetrahedra and " + std::to_string(P) + " points: beyond what a complex holds");
  const UsedPoints u = used_points(mesh);
  std::vector<glm::dvec4> pos = positions(mesh, o, u.used);
  const std::int64_t coincident = coincident_points(mesh, u.used, pos, graph);
  TetComplex c;
  c.tet_vertices.resize(4 * T);
  for (std::int64_t k = 0; k < 4 * T; ++k) c.tet_vertices[k] = u.new_id[mesh.tets[k]];
  std::int64_t reoriented = graph ? orient_graph_tets(c, mesh, u.used) : 0;
  c.position.assign(pos.begin(), pos.end());
  pos.clear();
  pos.shrink_to_fit();

  stages.start("renumber");
  std::vector<std::int64_t> order;  // order[new] = old tetrahedron
  renumber_for_locality(c, {}, &order);
  auto file_cell = [&](std::int64_t t) { return file_cell_of(mesh, order[t]); };

  stages.start("glue");
  try {
    glue_by_points(c, c.tet_vertices, neighbours_by_points(c.tet_vertices));
  } catch (const GluingError& e) {
    if (e.kind == GluingError::NonManifoldFacet)
      throw FileError(file, "cell " + std::to_string(file_cell(e.tet)) +
                                ": a face shared by three or more tetrahedra (the mesh is not a manifold there)");
    throw FileError(file, "cell " + std::to_string(file_cell(e.tet)) + ": " + e.what());
  }
  bool orientable = true;
  if (!graph) {
    stages.start("orient");
    const std::vector<std::int32_t> before = c.tet_vertices;
    try {
      orient_by_search(c);
      for (std::int64_t t = 0; t < T; ++t) reoriented += c.tet_vertices[4 * t + 2] != before[4 * t + 2];
    } catch (const std::runtime_error&) {
      orientable = false;  // the file's labels stay; validation finds the orientation-reversing loop
    }
  }

  stages.start("normals");
  compute_vertex_normals(c);
  c.provenance = provenance_of(file, o);
  if (graph) {
    c.field_name = o.field;
    c.field_scale = o.field_scale;
  }
  stages.start("validate", std::to_string(T) + " tetrahedra");
  const Validation v = validate(c);
  if (!v.ok)
    throw FileError(file, "not a valid complex: " + v.error +
                              (v.tet >= 0 && v.tet < T ? " (cell " + std::to_string(file_cell(v.tet)) + " of the file)" : ""));
  stages.stop();
  if (report) {
    report->format = mesh.format;
    report->file_points = P;
    report->file_tets = T;
    report->skipped_solids = mesh.skipped_solids;
    report->ignored_lower_dim = mesh.ignored_lower_dim;
    report->unused_points = P - static_cast<std::int64_t>(u.used.size());
    report->coincident_points = coincident;
    report->reoriented = reoriented;
    report->orientable = orientable && v.topology.orientable;
    report->topology = v.topology;
  }
  return c;
}

TetComplex import_complex(const std::string& path, const ImportOptions& options, ImportReport* report,
                          const ImportProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  if (progress) progress("read: " + path);
  const TetMesh mesh = read_tet_mesh(path);
  if (report) report->stages.push_back({"read", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
  return complex_from_mesh(mesh, options, report, progress);
}

}  // namespace hs
