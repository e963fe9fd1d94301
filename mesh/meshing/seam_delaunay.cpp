#include "meshing/seam_delaunay.h"

#define TETLIBRARY
#include <tetgen.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace hs {

namespace {

double orient(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  return glm::dot(b - a, glm::cross(c - a, d - a));
}

// Centre of the sphere through a, b, c, d (d - a, c - a, b - a not coplanar).
glm::dvec3 circumcentre(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const glm::dvec3 u = b - a, v = c - a, w = d - a;
  const double den = 2.0 * glm::dot(u, glm::cross(v, w));
  return a + (glm::dot(u, u) * glm::cross(v, w) + glm::dot(v, v) * glm::cross(w, u) +
              glm::dot(w, w) * glm::cross(u, v)) /
                 den;
}

// Centre of the circle through a, b, c, in their plane.
glm::dvec3 circumcentre(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 u = b - a, v = c - a, n = glm::cross(u, v);
  return a + (glm::dot(u, u) * glm::cross(v, n) + glm::dot(v, v) * glm::cross(n, u)) / (2.0 * glm::dot(n, n));
}

// The augmented point set: the sites, then their copies within `margin` (scaled) of P.
struct Augmented {
  std::vector<glm::dvec3> scaled;     // what TetGen triangulates
  std::vector<std::int32_t> site;     // the site each point copies
  std::vector<std::uint8_t> motion;   // index into the motion list (0: the original)
};

Augmented augment(const BoxFaces& box, const std::vector<glm::dvec3>& sites, const std::vector<Motion>& motions,
                  const glm::dvec3& scale, double margin) {
  Augmented a;
  const std::size_t n = sites.size();
  a.scaled.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    a.scaled.push_back(sites[i] * scale);
    a.site.push_back(static_cast<std::int32_t>(i));
    a.motion.push_back(0);
  }
  for (std::size_t m = 1; m < motions.size(); ++m)
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec3 q = motions[m].apply(box, sites[i]);
      bool near = true;
      for (int k = 0; k < 3 && near; ++k)
        near = !box.identified(k) ||
               (q[k] >= box.lo[k] - margin / scale[k] && q[k] <= box.hi[k] + margin / scale[k]);
      if (!near) continue;
      a.scaled.push_back(q * scale);
      a.site.push_back(static_cast<std::int32_t>(i));
      a.motion.push_back(static_cast<std::uint8_t>(m));
    }
  return a;
}

void tetrahedralize_points(const std::vector<glm::dvec3>& points, tetgenio& out) {
  tetgenio in;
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
}

// Adds each original site's share of one augmented tetrahedron to its Voronoi cell's moments:
// the cell is the signed union of the simplices (site, edge midpoint, facet circumcentre,
// tetrahedron circumcentre) over the site's flags, a sign per flag from the tetrahedron's
// orientation (all positive when the circumcentres lie inside).
void add_voronoi_moments(const std::array<glm::dvec3, 4>& x, const std::array<std::int32_t, 4>& id, std::size_t n,
                         double weight, std::vector<double>& mass, std::vector<glm::dvec3>& moment) {
  const glm::dvec3 ct = circumcentre(x[0], x[1], x[2], x[3]);
  for (int i = 0; i < 4; ++i) {
    if (static_cast<std::size_t>(id[i]) >= n) continue;  // a copy: its original has its own
    for (int j = 0; j < 4; ++j) {
      if (j == i) continue;
      const glm::dvec3 mid = 0.5 * (x[i] + x[j]);
      for (int k = 0; k < 4; ++k) {
        if (k == i || k == j) continue;
        const int l = 6 - i - j - k;
        const glm::dvec3 cf = circumcentre(x[i], x[j], x[k]);
        const double sign = orient(x[i], x[j], x[k], x[l]) > 0.0 ? 1.0 : -1.0;
        const double v = sign * orient(x[i], mid, cf, ct) / 6.0;
        mass[id[i]] += weight * v;
        moment[id[i]] += weight * v * 0.25 * (x[i] + mid + cf + ct);
      }
    }
  }
}

}  // namespace

SeamTriangulation delaunay_across_seams(const BoxFaces& box, const std::vector<glm::dvec3>& sites,
                                        const SeamOptions& options) {
  const std::size_t n = sites.size();
  if (n < 4) throw std::invalid_argument("the seam triangulation needs at least 4 sites");
  const glm::dvec3 scale = options.scale;
  if (!(scale.x > 0.0 && scale.y > 0.0 && scale.z > 0.0)) throw std::invalid_argument("the metric's scale must be positive");
  const glm::dvec3 extent = (box.hi - box.lo) * scale;
  const double volume = extent.x * extent.y * extent.z;
  SeamTriangulation r;
  r.motions.push_back(Motion{});
  for (const Motion& m : neighbour_motions(box)) r.motions.push_back(m);
  // Three and a half mean spacings: the farthest circumsphere of 800,000 Monte Carlo sites on
  // torus3 reached 3.04 (relaxed sites reach less), and a second attempt costs a whole run.
  double margin = 3.5 * std::cbrt(volume / double(n)), next_margin = margin;
  for (int attempt = 1; attempt <= 5; ++attempt, margin = next_margin) {
    for (int k = 0; k < 3; ++k)
      if (box.identified(k) && margin > extent[k])
        throw TooCoarseForSeams("the copies of the sites would reach past the next copy of P along axis " +
                                std::to_string(k));
    const Augmented a = augment(box, sites, r.motions, scale, margin);
    tetgenio out;
    tetrahedralize_points(a.scaled, out);
    r.copies = static_cast<std::int64_t>(a.scaled.size() - n);
    r.tets.clear();
    r.corner_motion.clear();
    std::vector<double> mass;
    std::vector<glm::dvec3> moment;
    if (options.centroid_weight) {
      mass.assign(n, 0.0);
      moment.assign(n, glm::dvec3(0.0));
    }
    double kept_volume = 0.0;
    double needed = 0.0;  // how far beyond P the kept circumspheres reach
    for (int t = 0; t < out.numberoftetrahedra; ++t) {
      std::array<std::int32_t, 4> id;
      std::array<glm::dvec3, 4> x;
      int lowest = 0;
      for (int i = 0; i < 4; ++i) {
        id[i] = out.tetrahedronlist[4 * t + i];
        x[i] = a.scaled[id[i]];
        if (a.site[id[i]] < a.site[id[lowest]]) lowest = i;
      }
      if (options.centroid_weight && std::any_of(id.begin(), id.end(), [&](std::int32_t v) { return std::size_t(v) < n; })) {
        const glm::dvec3 centre = 0.25 * (x[0] + x[1] + x[2] + x[3]) / scale;
        add_voronoi_moments(x, id, n, options.centroid_weight(wrap_into(box, centre)), mass, moment);
      }
      if (static_cast<std::size_t>(id[lowest]) >= n) continue;  // another copy of this class is kept
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < i; ++j)
          if (a.site[id[i]] == a.site[id[j]])
            throw TooCoarseForSeams("a tetrahedron joins two copies of one site");
      // Sites exist only between a free axis's faces: the part of the circumsphere there (a
      // cap when a tetrahedron on a free face is flat and its sphere large) must lie where
      // every copy is present.
      const glm::dvec3 c = circumcentre(x[0], x[1], x[2], x[3]);
      const double radius2 = glm::dot(x[0] - c, x[0] - c);
      double outside2 = 0.0;
      for (int k = 0; k < 3; ++k)
        if (!box.identified(k)) {
          const double d = std::max({box.lo[k] * scale[k] - c[k], 0.0, c[k] - box.hi[k] * scale[k]});
          outside2 += d * d;
        }
      const double reach = std::sqrt(std::max(radius2 - outside2, 0.0));
      for (int k = 0; k < 3; ++k)
        if (box.identified(k)) needed = std::max({needed, box.lo[k] * scale[k] - (c[k] - reach),
                                                  c[k] + reach - box.hi[k] * scale[k]});
      double d = orient(x[0], x[1], x[2], x[3]);
      if (d == 0.0) throw std::runtime_error("TetGen produced a flat tetrahedron");
      const bool swap = d < 0.0;
      kept_volume += std::abs(d) / 6.0;
      for (int i = 0; i < 4; ++i) {
        const int from = swap && i >= 2 ? 5 - i : i;
        r.tets.push_back(a.site[id[from]]);
        r.corner_motion.push_back(a.motion[id[from]]);
      }
    }
    if (needed > margin || std::abs(kept_volume - volume) > 1e-9 * volume) {
      // Again with copies past the farthest sphere: a tetrahedron of the truncated set that
      // was missing can reach only a little farther than those that were there.
      next_margin = std::max(1.25 * needed, 1.6 * margin);
      continue;
    }
    if (options.centroid_weight) {
      r.centroids.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        r.centroids[i] = mass[i] > 0.0 ? moment[i] / mass[i] / scale : sites[i];
    }
    return r;
  }
  throw std::runtime_error("the seam triangulation did not close: no margin up to " + std::to_string(margin) +
                           " held every circumsphere");
}

}  // namespace hs
