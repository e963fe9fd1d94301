#include "meshing/seam_delaunay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "files/threads.h"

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
  std::vector<glm::dvec3> scaled;     // what the triangulator sees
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

// Adds each original site's share of one augmented tetrahedron to its Voronoi cell's moments:
// the cell is the signed union of the simplices (site, edge midpoint, facet circumcentre,
// tetrahedron circumcentre) over the site's flags, a sign per flag from the tetrahedron's
// orientation (all positive when the circumcentres lie inside).
void add_voronoi_moments(const std::array<glm::dvec3, 4>& x, const glm::dvec3& ct, const std::array<std::int32_t, 4>& id,
                         std::size_t n, double weight, std::vector<double>& mass, std::vector<glm::dvec3>& moment) {
  // Facet l's circumcentre, and the orientation of (i, j, k, l) from the tetrahedron's: the
  // parity of that permutation of (0, 1, 2, 3) times the tetrahedron's sign.
  std::array<glm::dvec3, 4> cf;
  for (int l = 0; l < 4; ++l) cf[l] = circumcentre(x[l == 0 ? 1 : 0], x[l <= 1 ? 2 : 1], x[l <= 2 ? 3 : 2]);
  const double tet_sign = orient(x[0], x[1], x[2], x[3]) > 0.0 ? 1.0 : -1.0;
  for (int i = 0; i < 4; ++i) {
    if (static_cast<std::size_t>(id[i]) >= n) continue;  // a copy: its original has its own
    for (int j = 0; j < 4; ++j) {
      if (j == i) continue;
      const glm::dvec3 mid = 0.5 * (x[i] + x[j]);
      for (int k = 0; k < 4; ++k) {
        if (k == i || k == j) continue;
        const int l = 6 - i - j - k;
        const int perm[4] = {i, j, k, l};
        int inversions = 0;
        for (int p = 0; p < 4; ++p)
          for (int q = p + 1; q < 4; ++q) inversions += perm[p] > perm[q];
        const double sign = inversions % 2 ? -tet_sign : tet_sign;
        const double v = sign * orient(x[i], mid, cf[l], ct) / 6.0;
        mass[id[i]] += weight * v;
        moment[id[i]] += weight * v * 0.25 * (x[i] + mid + cf[l] + ct);
      }
    }
  }
}


// What one part of the scan over the found tetrahedra gathers.
struct ScanPart {
  std::vector<std::int32_t> tets;
  std::vector<std::uint8_t> corner_motion;
  std::vector<double> mass;  // the Voronoi cells' moments, when asked
  std::vector<glm::dvec3> moment;
  double kept_volume = 0.0;
  double needed = 0.0;  // how far beyond P the kept circumspheres reach
  std::string error;    // the first refusal, if any
  bool too_coarse = false;
};

// Tetrahedra [begin, end) of `found`: the moments of the originals' cells, and the class
// representatives kept, oriented, with the reach of their circumspheres. Does not throw.
void scan(const BoxFaces& box, const Augmented& a, const TetQuads& found, std::size_t n,
          const glm::dvec3& scale, const SeamOptions& options, bool moments, std::size_t begin, std::size_t end,
          ScanPart& part) {
  if (moments) {
    part.mass.assign(n, 0.0);
    part.moment.assign(n, glm::dvec3(0.0));
  }
  part.tets.reserve(4 * (end - begin) * n / a.scaled.size() + 64);
  part.corner_motion.reserve(part.tets.capacity());
  try {
    for (std::size_t t = begin; t < end; ++t) {
      std::array<std::int32_t, 4> id;
      std::array<glm::dvec3, 4> x;
      int lowest = 0;
      for (int i = 0; i < 4; ++i) {
        id[i] = found[t][i];
        x[i] = a.scaled[id[i]];
        if (a.site[id[i]] < a.site[id[lowest]]) lowest = i;
      }
      const glm::dvec3 c = circumcentre(x[0], x[1], x[2], x[3]);
      if (moments && std::size_t(id[0]) < n) {  // id[0] is the lowest: some corner is an original
        const glm::dvec3 centre = 0.25 * (x[0] + x[1] + x[2] + x[3]) / scale;
        add_voronoi_moments(x, c, id, n, options.centroid_weight(wrap_into(box, centre)), part.mass, part.moment);
      }
      if (static_cast<std::size_t>(id[lowest]) >= n) continue;  // another copy of this class is kept
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < i; ++j)
          if (a.site[id[i]] == a.site[id[j]]) {
            part.error = "a tetrahedron joins two copies of one site";
            part.too_coarse = true;
            return;
          }
      // Sites exist only between a free axis's faces: the part of the circumsphere there (a
      // cap when a tetrahedron on a free face is flat and its sphere large) must lie where
      // every copy is present.
      const double radius2 = glm::dot(x[0] - c, x[0] - c);
      double outside2 = 0.0;
      for (int k = 0; k < 3; ++k)
        if (!box.identified(k)) {
          const double d = std::max({box.lo[k] * scale[k] - c[k], 0.0, c[k] - box.hi[k] * scale[k]});
          outside2 += d * d;
        }
      const double reach = std::sqrt(std::max(radius2 - outside2, 0.0));
      for (int k = 0; k < 3; ++k)
        if (box.identified(k))
          part.needed = std::max({part.needed, box.lo[k] * scale[k] - (c[k] - reach), c[k] + reach - box.hi[k] * scale[k]});
      const double d = orient(x[0], x[1], x[2], x[3]);
      if (d == 0.0) {
        part.error = triangulator_name(options.triangulator) + " produced a flat tetrahedron";
        return;
      }
      const bool swap = d < 0.0;
      part.kept_volume += std::abs(d) / 6.0;
      for (int i = 0; i < 4; ++i) {
        const int from = swap && i >= 2 ? 5 - i : i;
        part.tets.push_back(a.site[id[from]]);
        part.corner_motion.push_back(a.motion[id[from]]);
      }
    }
  } catch (const std::exception& e) {
    part.error = e.what();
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
  r.triangulator = options.triangulator;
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
    const TetQuads found = delaunay_tetrahedra(a.scaled, options.triangulator, options.threads);
    const std::size_t found_tets = found.size();
    r.copies = static_cast<std::int64_t>(a.scaled.size() - n);
    // The scan in two fixed halves of the canonical order, on two threads where there are
    // two: each half its own moments, kept tetrahedra and sums, added in half order, so the
    // result does not depend on the thread count.
    std::array<ScanPart, 2> parts;
    const bool moments = static_cast<bool>(options.centroid_weight);
    on_threads(std::min(options.threads, 2u), [&](unsigned k) {
      const unsigned step = std::min(options.threads, 2u);
      for (unsigned p = k; p < parts.size(); p += step)
        scan(box, a, found, n, scale, options, moments, found_tets * p / parts.size(),
             found_tets * (p + 1) / parts.size(), parts[p]);
    });
    for (const ScanPart& part : parts)
      if (!part.error.empty()) {
        if (part.too_coarse) throw TooCoarseForSeams(part.error);
        throw std::runtime_error(part.error);
      }
    r.tets = std::move(parts[0].tets);
    r.corner_motion = std::move(parts[0].corner_motion);
    r.tets.insert(r.tets.end(), parts[1].tets.begin(), parts[1].tets.end());
    r.corner_motion.insert(r.corner_motion.end(), parts[1].corner_motion.begin(), parts[1].corner_motion.end());
    const double kept_volume = parts[0].kept_volume + parts[1].kept_volume;
    const double needed = std::max(parts[0].needed, parts[1].needed);
    if (needed > margin || std::abs(kept_volume - volume) > 1e-9 * volume) {
      // Again with copies past the farthest sphere: a tetrahedron of the truncated set that
      // was missing can reach only a little farther than those that were there.
      next_margin = std::max(1.25 * needed, 1.6 * margin);
      continue;
    }
    if (options.centroid_weight) {
      r.centroids.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double mass = parts[0].mass[i] + parts[1].mass[i];
        r.centroids[i] = mass > 0.0 ? (parts[0].moment[i] + parts[1].moment[i]) / mass / scale : sites[i];
      }
    }
    return r;
  }
  throw std::runtime_error("the seam triangulation did not close: no margin up to " + std::to_string(margin) +
                           " held every circumsphere");
}

}  // namespace hs
