#include "complex/quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "files/threads.h"

namespace hs {

namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// The angle at edge (a, b) between the half-planes towards c and towards d: the angle between
// c - a and d - a with their parts along the edge removed (any dimension).
double dihedral(const glm::dvec4& a, const glm::dvec4& b, const glm::dvec4& c, const glm::dvec4& d) {
  const glm::dvec4 e = b - a;
  const double ee = glm::dot(e, e);
  if (!(ee > 0.0)) return 0.0;
  const glm::dvec4 u = (c - a) - e * (glm::dot(c - a, e) / ee), v = (d - a) - e * (glm::dot(d - a, e) / ee);
  const double uu = glm::length(u), vv = glm::length(v);
  if (!(uu > 0.0 && vv > 0.0)) return 0.0;
  return std::acos(std::clamp(glm::dot(u, v) / (uu * vv), -1.0, 1.0)) * kDegrees;
}

// The circumradius within the tetrahedron's 3-space: the edges from p0 in an orthonormal basis
// of their span (Gram-Schmidt), then the 3 x 3 system 2 u_i . c = |u_i|^2. Infinite when the
// points span less than three dimensions.
double circumradius(const glm::dvec4& p0, const glm::dvec4& p1, const glm::dvec4& p2, const glm::dvec4& p3) {
  const glm::dvec4 e[3] = {p1 - p0, p2 - p0, p3 - p0};
  glm::dvec4 q[3];
  double u[3][3] = {};  // u[i][k]: edge i along basis vector k
  for (int i = 0; i < 3; ++i) {
    glm::dvec4 w = e[i];
    for (int k = 0; k < i; ++k) w -= q[k] * glm::dot(w, q[k]);
    const double n = glm::length(w);
    if (!(n > 1e-300)) return std::numeric_limits<double>::infinity();
    q[i] = w / n;
  }
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) u[i][k] = glm::dot(e[i], q[k]);
  // Cramer's rule on 2 U c = r.
  const double r[3] = {glm::dot(e[0], e[0]), glm::dot(e[1], e[1]), glm::dot(e[2], e[2])};
  const auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  double m[3][3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) m[i][k] = 2.0 * u[i][k];
  const double d = det3(m);
  if (!(std::fabs(d) > 0.0)) return std::numeric_limits<double>::infinity();
  double c[3];
  for (int k = 0; k < 3; ++k) {
    double mk[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mk[i][j] = j == k ? r[i] : m[i][j];
    c[k] = det3(mk) / d;
  }
  return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

// The value at fraction f of the sorted order (nearest rank).
float quantile(std::vector<float>& v, double f) {
  if (v.empty()) return 0.0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(f * double(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

TetShape tet_shape(const glm::dvec4& p0, const glm::dvec4& p1, const glm::dvec4& p2, const glm::dvec4& p3) {
  const std::array<glm::dvec4, 4> p{p0, p1, p2, p3};
  // Edge (i, j) with its opposite pair (k, l).
  static constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                       {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  TetShape s;
  s.min_dihedral = 180.0;
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& e : kEdges) {
    const double a = dihedral(p[e[0]], p[e[1]], p[e[2]], p[e[3]]);
    s.min_dihedral = std::min(s.min_dihedral, a);
    s.max_dihedral = std::max(s.max_dihedral, a);
    shortest = std::min(shortest, glm::length(p[e[1]] - p[e[0]]));
  }
  const double r = circumradius(p0, p1, p2, p3);
  s.radius_edge = shortest > 0.0 ? r / shortest : std::numeric_limits<double>::infinity();
  if (!std::isfinite(s.radius_edge)) s.min_dihedral = 0.0;
  return s;
}

MeshQuality measure_quality(const TetComplex& c) {
  MeshQuality q;
  q.tets = c.num_tets();
  if (q.tets == 0) return q;
  std::vector<float> min_angle(static_cast<std::size_t>(q.tets)), ratio(static_cast<std::size_t>(q.tets));
  // Ranges of tetrahedra on every thread; minima, maxima and counts do not depend on the split.
  struct Part {
    std::int64_t under_10 = 0, under_5 = 0;
    double min_dihedral = 180.0, radius_edge_max = 0.0;
    double edge_min = std::numeric_limits<double>::infinity(), edge_max = 0.0;
  };
  const unsigned threads = static_cast<unsigned>(std::clamp<std::int64_t>(q.tets / 65536, 1, hardware_threads()));
  std::vector<Part> parts(threads);
  on_threads(threads, [&](unsigned k) {
    Part& r = parts[k];
    for (std::int64_t t = q.tets * k / threads; t < q.tets * (k + 1) / threads; ++t) {
      glm::dvec4 p[4];
      for (int i = 0; i < 4; ++i) p[i] = glm::dvec4(c.position[c.vertex(t, i)]);
      const TetShape s = tet_shape(p[0], p[1], p[2], p[3]);
      min_angle[t] = static_cast<float>(s.min_dihedral);
      ratio[t] = static_cast<float>(s.radius_edge);
      r.min_dihedral = std::min(r.min_dihedral, s.min_dihedral);
      r.radius_edge_max = std::max(r.radius_edge_max, s.radius_edge);
      r.under_10 += s.min_dihedral < 10.0;
      r.under_5 += s.min_dihedral < 5.0;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const double l = glm::length(p[j] - p[i]);
          r.edge_min = std::min(r.edge_min, l);
          r.edge_max = std::max(r.edge_max, l);
        }
    }
  });
  std::int64_t under_10 = 0, under_5 = 0;
  q.min_dihedral = 180.0;
  q.edge_min = std::numeric_limits<double>::infinity();
  for (const Part& r : parts) {
    under_10 += r.under_10;
    under_5 += r.under_5;
    q.min_dihedral = std::min(q.min_dihedral, r.min_dihedral);
    q.radius_edge_max = std::max(q.radius_edge_max, r.radius_edge_max);
    q.edge_min = std::min(q.edge_min, r.edge_min);
    q.edge_max = std::max(q.edge_max, r.edge_max);
  }
  // The percentiles in single precision (a percentile, not a bit, is what they report).
  q.p1_dihedral = quantile(min_angle, 0.01);
  q.radius_edge_median = quantile(ratio, 0.5);
  q.radius_edge_p99 = quantile(ratio, 0.99);
  q.below_10 = double(under_10) / double(q.tets);
  q.below_5 = double(under_5) / double(q.tets);
  return q;
}

}  // namespace hs
