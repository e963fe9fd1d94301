#include "meshing/box_sites.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

#include "complex/quality.h"
#include "meshing/curvature.h"
#include "meshing/memory_estimate.h"
#include "meshing/rng.h"

namespace hs {

namespace {

const BoxFaces& box_of(const Model& model) {
  if (!model.domain.box) throw std::invalid_argument(model.name + ": P is not a box; its seams cannot be copied");
  return *model.domain.box;
}

}  // namespace

Sizing size_sites(const Model& model, const SiteOptions& options) {
  Sizing s;
  const int n = lattice_size(options);
  if (options.density == SiteDensity::Paper) {
    s.field = sample_curvature(model, options.measure, n, options.floor_fraction);
    return s;
  }
  const BoxFaces& box = box_of(model);
  CurvatureField& f = s.field;
  f.lo = box.lo;
  f.n = n;
  f.cell = (box.hi - box.lo) / double(n);
  const std::size_t cells = static_cast<std::size_t>(n) * n * n;
  std::vector<std::array<double, 6>> h(cells);  // the second form's upper triangle
  glm::dvec3 mean_g(0.0);
  for (std::size_t c = 0; c < cells; ++c) {
    const glm::dvec3 p = f.lo + f.cell * glm::dvec3(c % n + 0.5, (c / n) % n + 0.5, c / (std::size_t(n) * n) + 0.5);
    const Curvature k = weingarten(*model.phi, p);
    h[c] = {k.second_form[0][0], k.second_form[0][1], k.second_form[0][2],
            k.second_form[1][1], k.second_form[1][2], k.second_form[2][2]};
    mean_g += glm::dvec3(k.first_form[0][0], k.first_form[1][1], k.first_form[2][2]) / double(cells);
  }
  s.scale = glm::sqrt(mean_g);
  // The curvature in the Delaunay metric: the eigenvalues of S^-1 h S^-1, the chord error of a
  // unit step there (times 8). Isotropic steps of length l make chord errors l^2 lambda / 8.
  const glm::dvec3& S = s.scale;
  for (std::size_t c = 0; c < cells; ++c) {
    double b[3][3] = {{h[c][0] / (S.x * S.x), h[c][1] / (S.x * S.y), h[c][2] / (S.x * S.z)},
                      {h[c][1] / (S.x * S.y), h[c][3] / (S.y * S.y), h[c][4] / (S.y * S.z)},
                      {h[c][2] / (S.x * S.z), h[c][4] / (S.y * S.z), h[c][5] / (S.z * S.z)}};
    const glm::dvec3 e = glm::abs(symmetric_eigenvalues(b));
    h[c][0] = options.measure == CurvatureMeasure::MaxPrincipal ? std::max({e.x, e.y, e.z}) : std::cbrt(e.x * e.y * e.z);
  }
  // Spacing l ~ lambda^(-1/2) makes the chord error the same everywhere: lambda^(3/2) sites per
  // unit volume of the metric (a constant multiple of P's). Curvature below a millionth of the
  // inverse diameter is flat (finite differences leave about that much on a flat phi).
  const double flat = 1e-6 / glm::length((box.hi - box.lo) * S);
  f.sample.resize(cells);
  double mean = 0.0;
  for (std::size_t c = 0; c < cells; ++c) {
    f.sample[c] = std::pow(std::max(h[c][0], flat), 1.5);
    mean += f.sample[c] / double(cells);
  }
  // The paper's floor: every cell at least floor_fraction of the mean density, so that flat
  // regions still get sites.
  for (double& x : f.sample) x = std::max(x, options.floor_fraction * mean);
  return s;
}

namespace {

class BoxSiteBuilder {
 public:
  BoxSiteBuilder(const Model& m, const SiteOptions& o) : box_(box_of(m)), opt_(o), rng_(o.seed) {
    m.domain.check();
    if (o.sites < 8) throw std::invalid_argument("at least 8 sites are needed, got " + std::to_string(o.sites));
    out_.sizing = size_sites(m, o);
    out_.density_scale = double(o.sites) / out_.sizing.field.integral();
    const glm::dvec3 S = out_.sizing.scale;
    metric_volume_ = S.x * S.y * S.z;
    // The seams copy sites three and a half mean spacings deep, within one copy of P: three
    // at the least.
    const glm::dvec3 extent = (box_.hi - box_.lo) * S;
    double shortest = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
      if (box_.identified(a)) shortest = std::min(shortest, extent[a]);
    const double needed = extent.x * extent.y * extent.z * std::pow(3.0 / shortest, 3.0);
    if (std::isfinite(shortest) && double(o.sites) < needed)
      throw std::invalid_argument("--sites " + std::to_string(o.sites) +
                                  " is too few for this box: the seams need about " +
                                  std::to_string(std::llround(std::ceil(needed))) +
                                  " sites or more (copies of the sites reach three spacings across each identified "
                                  "face)");
    const double boundary = boundary_sites(false);
    if (!(std::isfinite(boundary) && boundary <= static_cast<double>(o.sites)))
      refuse_unresolvable(m.domain, boundary, o.sites);
  }

  BoxSiteSet build() {
    boundary_sites(true);
    out_.fixed = static_cast<std::int64_t>(out_.points.size());
    add_interior_sites();
    return std::move(out_);
  }

 private:
  // Sites per unit volume of the Delaunay metric at p.
  double metric_density(const glm::dvec3& p) const { return out_.density(p) / metric_volume_; }

  // The free faces' sites, their edges' and corners': counted (by quadrature, no random
  // numbers) or placed. A feature pins each of some free axes to one of its two faces; the
  // others run over [lo, hi) if identified, (lo, hi) if free.
  double boundary_sites(bool place) {
    double total = 0.0;
    const int free_axes = (!box_.identified(0)) + (!box_.identified(1)) + (!box_.identified(2));
    for (int pinned = 1; pinned < 8; ++pinned) {
      bool ok = true;
      for (int a = 0; a < 3; ++a) ok &= !((pinned >> a) & 1) || !box_.identified(a);
      if (!ok || free_axes == 0) continue;
      const int dim = 3 - __builtin_popcount(static_cast<unsigned>(pinned));
      for (int side = 0; side < 8; ++side) {
        if (side & ~pinned) continue;
        glm::dvec3 base;
        for (int a = 0; a < 3; ++a) base[a] = (side >> a) & 1 ? box_.hi[a] : box_.lo[a];
        std::vector<int> open;
        for (int a = 0; a < 3; ++a)
          if (!((pinned >> a) & 1)) open.push_back(a);
        pinned_ = static_cast<std::uint8_t>(pinned);
        if (dim == 0) total += place ? corner(base) : 1.0;
        if (dim == 1) total += edge(base, open[0], place);
        if (dim == 2) total += face(base, open[0], open[1], place);
      }
    }
    return total;
  }

  // A boundary site, its pinned coordinates those of the feature it lies on.
  void add_boundary(const glm::dvec3& p) {
    out_.points.push_back(p);
    out_.pinned.push_back(pinned_);
  }

  double corner(const glm::dvec3& p) {
    add_boundary(p);
    ++out_.corners;
    return 1.0;
  }

  // Jittered quantiles of density^(1/3) along the open axis.
  double edge(const glm::dvec3& base, int axis, bool place) {
    const int steps = 256;
    const double length = (box_.hi[axis] - box_.lo[axis]) * out_.sizing.scale[axis];
    std::vector<double> cdf(steps + 1, 0.0);
    for (int s = 0; s < steps; ++s) {
      glm::dvec3 p = base;
      p[axis] = box_.lo[axis] + (box_.hi[axis] - box_.lo[axis]) * (s + 0.5) / steps;
      cdf[s + 1] = cdf[s] + kEdgeFactor * std::cbrt(metric_density(p)) * length / steps;
    }
    if (!place) return cdf[steps];
    const int count = static_cast<int>(std::lround(cdf[steps]));
    const bool closed = box_.identified(axis);  // a circle: no end points to keep clear of
    for (int k = 0; k < count; ++k) {
      const double target = (k + 0.5 + 0.5 * (rng_.uniform() - 0.5)) / count * cdf[steps];
      const int s = static_cast<int>(std::upper_bound(cdf.begin(), cdf.end(), target) - cdf.begin()) - 1;
      const double frac = (target - cdf[s]) / std::max(cdf[s + 1] - cdf[s], 1e-300);
      const double t = std::clamp((s + frac) / steps, closed ? 0.0 : 1e-6, 1.0 - 1e-6);
      glm::dvec3 p = base;
      p[axis] = box_.lo[axis] + (box_.hi[axis] - box_.lo[axis]) * t;
      add_boundary(p);
      ++out_.on_edges;
    }
    return count;
  }

  // Rejection sampling by density^(2/3) over the face spanned by open axes u and v.
  double face(const glm::dvec3& base, int u, int v, bool place) {
    const double area = (box_.hi[u] - box_.lo[u]) * (box_.hi[v] - box_.lo[v]) * out_.sizing.scale[u] *
                        out_.sizing.scale[v];
    auto at = [&](double su, double sv) {
      glm::dvec3 p = base;
      p[u] = box_.lo[u] + (box_.hi[u] - box_.lo[u]) * su;
      p[v] = box_.lo[v] + (box_.hi[v] - box_.lo[v]) * sv;
      return p;
    };
    const int grid = 32;
    double mean = 0.0, peak = 0.0;
    for (int i = 0; i < grid; ++i)
      for (int j = 0; j < grid; ++j) {
        const double r = std::pow(metric_density(at((i + 0.5) / grid, (j + 0.5) / grid)), 2.0 / 3.0);
        mean += r / (grid * grid);
        peak = std::max(peak, r);
      }
    const double expected = kFacetFactor * mean * area;
    if (!place) return expected;
    const std::int64_t count = std::llround(expected);
    auto coordinate = [&](int axis) {
      const double x = rng_.uniform();
      return box_.identified(axis) ? x : std::clamp(x, 1e-6, 1.0 - 1e-6);
    };
    for (std::int64_t s = 0; s < count; ++s) {
      glm::dvec3 p;
      do p = at(coordinate(u), coordinate(v));
      while (rng_.uniform() * peak > std::pow(metric_density(p), 2.0 / 3.0));
      add_boundary(p);
      ++out_.on_facets;
    }
    return double(count);
  }

  void add_interior_sites() {
    const std::int64_t want = std::max<std::int64_t>(opt_.sites - out_.fixed, 0);
    const CurvatureField& f = out_.sizing.field;
    std::vector<double> cdf(f.sample.size());
    std::partial_sum(f.sample.begin(), f.sample.end(), cdf.begin());
    const double margin = 1e-6 * glm::length(box_.hi - box_.lo);
    std::int64_t draws = 0;
    for (std::int64_t s = 0; s < want; ++s) {
      glm::dvec3 p;
      bool inside;
      do {
        const double r = rng_.uniform() * cdf.back();
        const std::size_t node =
            std::min<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), r) - cdf.begin(), cdf.size() - 1);
        const std::size_t x = node % f.n, y = (node / f.n) % f.n, z = node / (std::size_t(f.n) * f.n);
        p = f.lo + f.cell * glm::dvec3(x + rng_.uniform(), y + rng_.uniform(), z + rng_.uniform());
        if (++draws > 1000 * (want + 1))
          throw std::invalid_argument("no site lands inside the box's margin: an axis is too thin to mesh");
        inside = true;
        for (int a = 0; a < 3; ++a)
          inside &= box_.identified(a) ? p[a] < box_.hi[a]
                                       : p[a] > box_.lo[a] + margin && p[a] < box_.hi[a] - margin;
      } while (!inside);
      out_.points.push_back(p);
      out_.pinned.push_back(0);
    }
    out_.interior = want;
  }

  const BoxFaces& box_;
  SiteOptions opt_;
  Rng rng_;
  BoxSiteSet out_;
  double metric_volume_ = 1.0;
  std::uint8_t pinned_ = 0;  // the feature boundary_sites is placing
};

}  // namespace

BoxSiteSet generate_box_sites(const Model& model, const SiteOptions& options) {
  return BoxSiteBuilder(model, options).build();
}

void relax_box_sites(const BoxFaces& box, BoxSiteSet& sites, int iterations, Triangulator triangulator) {
  const glm::dvec3 S = sites.sizing.scale;
  const double metric_volume = S.x * S.y * S.z;
  SeamOptions o;
  o.scale = S;
  o.triangulator = triangulator;
  o.centroid_weight = [&](const glm::dvec3& p) { return std::pow(sites.density(p), 5.0 / 3.0); };
  for (int it = 0; it < iterations; ++it) {
    const SeamTriangulation t = delaunay_across_seams(box, sites.points, o);
    for (std::size_t i = static_cast<std::size_t>(sites.fixed); i < sites.points.size(); ++i) {
      glm::dvec3 p = wrap_into(box, t.centroids[i]);
      const double spacing = std::cbrt(metric_volume / sites.density(p));  // in the metric's lengths
      for (int a = 0; a < 3; ++a) {
        if (box.identified(a)) continue;
        const double keep = std::min(spacing / (3.0 * S[a]), 0.25 * (box.hi[a] - box.lo[a]));
        p[a] = std::clamp(p[a], box.lo[a] + keep, box.hi[a] - keep);
      }
      sites.points[i] = p;
    }
    ++sites.relaxed;
  }
}

namespace {

// Each site's worst (smallest) dihedral angle in R^4 over the tetrahedra around it.
std::vector<double> worst_angles(const std::vector<glm::dvec4>& image, const SeamTriangulation& t) {
  std::vector<double> worst(image.size(), 180.0);
  for (std::size_t k = 0; k < t.tets.size() / 4; ++k) {
    const std::int32_t* v = &t.tets[4 * k];
    const double a = tet_shape(image[v[0]], image[v[1]], image[v[2]], image[v[3]]).min_dihedral;
    for (int i = 0; i < 4; ++i) worst[v[i]] = std::min(worst[v[i]], a);
  }
  return worst;
}

}  // namespace

std::int64_t perturb_slivers(const Model& model, BoxSiteSet& sites, SeamTriangulation& t, double min_angle,
                             int rounds, std::uint64_t seed, double step, bool keep_minimum) {
  const BoxFaces& box = *model.domain.box;
  const glm::dvec3 S = sites.sizing.scale;
  const double metric_volume = S.x * S.y * S.z;
  SeamOptions o;
  o.scale = S;
  o.triangulator = t.triangulator;  // each round as the triangulation it refines
  std::vector<glm::dvec4> image(sites.points.size());
  for (std::size_t v = 0; v < image.size(); ++v) image[v] = model.phi->eval(sites.points[v]);
  Rng rng(seed ^ 0x5eed511e7ull);
  std::vector<char> moved(sites.points.size(), 0);
  // A move displaced by `step` spacings in a random direction within the site's free face.
  auto displaced = [&](std::int32_t v) {
    const std::uint8_t pinned = sites.pinned[v];
    auto on_face = [&](glm::dvec3 x) {
      for (int a = 0; a < 3; ++a)
        if ((pinned >> a) & 1) x[a] = 0.0;
      return x;
    };
    glm::dvec3 d;
    do d = glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    while (glm::dot(d, d) > 1.0 || glm::dot(on_face(d), on_face(d)) < 1e-4);
    const glm::dvec3 p = sites.points[v];
    const double spacing = std::cbrt(metric_volume / sites.density(p));
    glm::dvec3 q = wrap_into(box, p + step * spacing * glm::normalize(on_face(d)) / S);
    for (int a = 0; a < 3; ++a)
      if (!box.identified(a) && !((pinned >> a) & 1))
        q[a] = std::clamp(q[a], box.lo[a] + spacing / (3.0 * S[a]), box.hi[a] - spacing / (3.0 * S[a]));
    return q;
  };
  std::vector<double> before = worst_angles(image, t);
  for (int round = 0; round < rounds; ++round) {
    std::vector<std::int32_t> candidates;
    for (std::size_t v = 0; v < before.size(); ++v)
      if (before[v] < min_angle && sites.pinned[v] != 7) candidates.push_back(static_cast<std::int32_t>(v));
    if (candidates.empty()) break;
    const std::vector<glm::dvec3> start = sites.points;
    const SeamTriangulation start_t = t;
    for (const std::int32_t v : candidates) {
      sites.points[v] = displaced(v);
      image[v] = model.phi->eval(sites.points[v]);
    }
    t = delaunay_across_seams(box, sites.points, o);
    std::vector<double> after = worst_angles(image, t);
    bool reverted = false;
    for (const std::int32_t v : candidates) {
      if (after[v] >= before[v]) continue;
      sites.points[v] = start[v];
      image[v] = model.phi->eval(start[v]);
      reverted = true;
    }
    if (reverted) {
      t = delaunay_across_seams(box, sites.points, o);
      after = worst_angles(image, t);
    }
    // A site that did not move can lose by its neighbours' moves: with keep_minimum, a round
    // that leaves the smallest angle smaller than it found it is undone whole, and the rounds end.
    if (keep_minimum && *std::min_element(after.begin(), after.end()) < *std::min_element(before.begin(), before.end())) {
      sites.points = start;
      for (const std::int32_t v : candidates) image[v] = model.phi->eval(start[v]);
      t = start_t;
      break;
    }
    for (const std::int32_t v : candidates) moved[v] |= sites.points[v] != start[v];
    before = std::move(after);
  }
  return std::count(moved.begin(), moved.end(), 1);
}

}  // namespace hs
