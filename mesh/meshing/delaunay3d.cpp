#include "meshing/delaunay3d.h"

#define TETLIBRARY
#include <tetgen.h>

#if HS_HAVE_CGAL
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#endif

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "files/threads.h"
#include "meshing/spatial_order.h"

#if HS_HAVE_CGAL && defined(CGAL_LINKED_WITH_TBB)
#include <tbb/global_control.h>
#endif

namespace hs {

namespace {

void sort4(Quad& q) {  // a sorting network: five compare-exchanges
  auto cx = [&q](int i, int j) {
    if (q[j] < q[i]) std::swap(q[i], q[j]);
  };
  cx(0, 1), cx(2, 3), cx(0, 2), cx(1, 3), cx(1, 2);
}

// Each tetrahedron's indices ascending, then the tetrahedra in lexicographic order.
TetQuads canonical(TetQuads tets, std::size_t points, unsigned threads) {
  const std::size_t m = tets.size();
  Quad* q = tets.data();
  threads = std::max(1u, std::min(threads, 8u));
  on_threads(threads, [&](unsigned k) {
    for (std::size_t t = m * k / threads; t < m * (k + 1) / threads; ++t) sort4(q[t]);
  });
  TetQuads out(m, Quad{});
  bucket_sort(q, m, points, [](const Quad& x) { return x[0]; }, out.data(), threads);
  return out;
}

// Whether some four of the points span a tetrahedron: the farthest point from the first, the
// farthest from their line, the farthest from that plane, the last at a volume that rounding
// cannot make. (TetGen asserts, and stops the process, on a set that is flat along an axis.)
bool spans_space(const std::vector<glm::dvec3>& p) {
  auto farthest = [&](auto&& distance) {
    std::size_t best = 0;
    double d = -1.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (const double e = distance(p[i]); e > d) d = e, best = i;
    return std::make_pair(best, d);
  };
  const glm::dvec3 a = p[0];
  const auto [ib, ab2] = farthest([&](const glm::dvec3& x) { return glm::dot(x - a, x - a); });
  if (ab2 <= 0.0) return false;
  const glm::dvec3 b = p[ib];
  const auto [ic, area2] = farthest([&](const glm::dvec3& x) {
    const glm::dvec3 n = glm::cross(b - a, x - a);
    return glm::dot(n, n);
  });
  const glm::dvec3 n = glm::cross(b - a, p[ic] - a);
  const double volume = farthest([&](const glm::dvec3& x) { return std::abs(glm::dot(n, x - a)); }).second;
  return area2 > 0.0 && volume > 1e-12 * std::sqrt(area2) * std::sqrt(ab2);
}

TetQuads with_tetgen(const std::vector<glm::dvec3>& points) {
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points.size());
  in.pointlist = new REAL[3 * points.size()];
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = points[i][k];
  char switches[] = "zQ";  // the Delaunay tetrahedralization of the points, numbered from 0, quiet
  try {
    tetrahedralize(switches, &in, &out);
  } catch (int code) {
    throw std::runtime_error("TetGen failed with code " + std::to_string(code) + (code == 1 ? " (out of memory)" : ""));
  }
  if (out.numberoftetrahedra <= 0) throw std::runtime_error("TetGen produced no tetrahedra");
  TetQuads tets(static_cast<std::size_t>(out.numberoftetrahedra), Quad{});
  std::copy(out.tetrahedronlist, out.tetrahedronlist + 4 * tets.size(), tets.data()->data());
  return tets;
}

#if HS_HAVE_CGAL
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::int32_t, Kernel>;

template <class Concurrency>
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CGAL::Delaunay_triangulation_cell_base_3<Kernel>,
                                                 Concurrency>;

template <class Dt>
TetQuads finite_cells(const Dt& dt) {
  TetQuads tets(dt.number_of_finite_cells(), Quad{});
  std::size_t t = 0;
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c, ++t)
    for (int i = 0; i < 4; ++i) tets[t][i] = c->vertex(i)->info();
  return tets;
}

TetQuads with_cgal(const std::vector<glm::dvec3>& points, unsigned threads) {
  std::vector<std::pair<Kernel::Point_3, std::int32_t>> input;
  input.reserve(points.size());
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < points.size(); ++i) {
    input.emplace_back(Kernel::Point_3(points[i].x, points[i].y, points[i].z), static_cast<std::int32_t>(i));
    lo = glm::min(lo, points[i]);
    hi = glm::max(hi, points[i]);
  }
#ifdef CGAL_LINKED_WITH_TBB
  // Below ~20,000 points the locking costs more than the second thread gives.
  if (threads > 1 && points.size() >= 20000) {
    using Dt = CGAL::Delaunay_triangulation_3<Kernel, Tds<CGAL::Parallel_tag>>;
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    typename Dt::Lock_data_structure locks(CGAL::Bbox_3(lo.x, lo.y, lo.z, hi.x, hi.y, hi.z), 50);
    const Dt dt(input.begin(), input.end(), &locks);
    return finite_cells(dt);
  }
#else
  (void)threads;
#endif
  using Dt = CGAL::Delaunay_triangulation_3<Kernel, Tds<CGAL::Sequential_tag>>;
  const Dt dt(input.begin(), input.end());
  return finite_cells(dt);
}
#endif

}  // namespace

Triangulator default_triangulator() { return HS_HAVE_CGAL ? Triangulator::kCgal : Triangulator::kTetGen; }

std::string triangulator_name(Triangulator t) { return t == Triangulator::kCgal ? "cgal" : "tetgen"; }

Triangulator parse_triangulator(const std::string& name) {
  if (name == "tetgen") return Triangulator::kTetGen;
  if (name == "cgal") {
    if (!HS_HAVE_CGAL) throw std::invalid_argument("this build has no CGAL (configured with -DHS_WITH_CGAL=OFF): use tetgen");
    return Triangulator::kCgal;
  }
  throw std::invalid_argument("unknown triangulator '" + name + "' (cgal or tetgen)");
}

TetQuads delaunay_tetrahedra(const std::vector<glm::dvec3>& points, Triangulator with, unsigned threads) {
  if (points.size() < 4) throw std::invalid_argument("a tetrahedralization needs at least 4 points");
  if (points.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument("too many points for 32-bit indices");
  if (!spans_space(points)) throw std::runtime_error("the points are coplanar: they have no tetrahedra");
  TetQuads tets;
#if HS_HAVE_CGAL
  if (with == Triangulator::kCgal) tets = with_cgal(points, std::max(1u, threads));
#endif
  if (with == Triangulator::kTetGen) tets = with_tetgen(points);
  if (tets.size() == 0) throw std::runtime_error(triangulator_name(with) + " found no tetrahedron (are the points coplanar?)");
  return canonical(std::move(tets), points.size(), std::max(1u, threads));
}

}  // namespace hs
