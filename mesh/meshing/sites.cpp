#include "meshing/sites.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "meshing/box_sites.h"
#include "meshing/delaunay2d.h"
#include "meshing/memory_estimate.h"
#include "meshing/rng.h"

namespace hs {

int default_relax(const SiteOptions& o) {
  if (o.relax >= 0) return o.relax;
  if (o.density == SiteDensity::Paper) return 0;
  return o.sites <= kLargeMeshSites ? 4 : 1;
}

int default_sliver_rounds(const SiteOptions& o) {
  if (o.sliver_rounds >= 0) return o.sliver_rounds;
  return o.sites <= kLargeMeshSites ? 3 : 0;
}

double CurvatureField::at(const glm::dvec3& p) const {
  int idx[3];
  for (int k = 0; k < 3; ++k)
    idx[k] = std::clamp(static_cast<int>(std::floor((p[k] - lo[k]) / cell[k])), 0, n - 1);
  return sample[(static_cast<std::size_t>(idx[2]) * n + idx[1]) * n + idx[0]];
}

double CurvatureField::integral() const {
  return std::accumulate(sample.begin(), sample.end(), 0.0) * cell.x * cell.y * cell.z;
}

CurvatureField sample_curvature(const Model& model, CurvatureMeasure measure, int n,
                                double floor_fraction) {
  CurvatureField f;
  glm::dvec3 hi;
  model.domain.bounding_box(f.lo, hi);
  f.n = n;
  f.cell = (hi - f.lo) / double(n);
  f.sample.assign(static_cast<std::size_t>(n) * n * n, 0.0);
  double sum = 0.0;
  std::int64_t inside = 0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const glm::dvec3 c = f.lo + f.cell * glm::dvec3(x + 0.5, y + 0.5, z + 0.5);
        if (model.domain.inside_distance(c) < 0.0) continue;
        const Curvature k = weingarten(*model.phi, c);
        const double s = measure == CurvatureMeasure::MaxPrincipal ? k.max_abs : std::abs(k.gauss);
        f.sample[(static_cast<std::size_t>(z) * n + y) * n + x] = s;
        sum += s;
        ++inside;
      }
  const double mean = inside > 0 ? sum / double(inside) : 0.0;
  const double floor = mean > 0.0 ? floor_fraction * mean : 1.0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const glm::dvec3 c = f.lo + f.cell * glm::dvec3(x + 0.5, y + 0.5, z + 0.5);
        double& s = f.sample[(static_cast<std::size_t>(z) * n + y) * n + x];
        if (model.domain.inside_distance(c) >= 0.0) s = std::max(s, floor);
      }
  return f;
}

void refuse_unresolvable(const PolyhedralModel& P, double boundary, std::int64_t sites) {
  glm::dvec3 lo, hi;
  P.bounding_box(lo, hi);
  const glm::dvec3 extent = hi - lo;
  int thin = 0;
  for (int k = 1; k < 3; ++k)
    if (extent[k] < extent[thin]) thin = k;
  // Boundary sites grow as sites^(2/3): the count at which they fit is sites * ratio^3.
  const double ratio = boundary / static_cast<double>(sites);
  const double needed = static_cast<double>(sites) * ratio * ratio * ratio;
  const double longest = std::max({extent.x, extent.y, extent.z});
  const bool thin_box = !(extent[thin] * 4 >= longest);
  std::ostringstream msg;
  msg << "--sites " << sites << " is too few for this box: its corners, edges and faces alone would take ";
  if (std::isfinite(boundary) && boundary < 1e15) msg << "about " << std::llround(boundary);
  else msg << "more than 10^15";
  msg << " sites";
  if (thin_box)
    msg << " (axis " << thin << " spans " << extent[thin] << " of the longest " << longest
        << ": too thin to resolve at this site count)";
  msg << "; ";
  if (std::isfinite(needed) && needed < 1e12) msg << "use --sites " << std::llround(std::ceil(needed)) << " or more";
  if (thin_box) msg << (std::isfinite(needed) && needed < 1e12 ? ", or widen the axis" : "widen the axis");
  throw std::invalid_argument(msg.str());
}

namespace {

// Union-find whose links carry a parity: for edges, whether two identified edges run in
// opposite directions.
struct ParityUnionFind {
  std::vector<int> parent, parity;
  explicit ParityUnionFind(int n) : parent(n), parity(n, 0) { std::iota(parent.begin(), parent.end(), 0); }
  std::pair<int, int> find(int x) {
    int p = 0;
    while (parent[x] != x) {
      p ^= parity[x];
      x = parent[x];
    }
    return {x, p};
  }
  // Records that x and y are identified with relative parity `rel`; false on a contradiction.
  bool unite(int x, int y, int rel) {
    auto [rx, px] = find(x);
    auto [ry, py] = find(y);
    if (rx == ry) return (px ^ py) == rel;
    if (rx < ry) std::swap(rx, ry), std::swap(px, py);
    parent[rx] = ry;
    parity[rx] = px ^ py ^ rel;
    return true;
  }
};

class SiteBuilder {
 public:
  SiteBuilder(const Model& m, const SiteOptions& o) : model_(m), P_(m.domain), opt_(o), rng_(o.seed) {}

  SiteSet build() {
    P_.check();
    if (opt_.sites < 8) throw std::invalid_argument("at least 8 sites are needed, got " + std::to_string(opt_.sites));
    const int n = lattice_size(opt_);
    // The image's density where P is a box (size_sites, meshing/box_sites.h); the paper's
    // elsewhere, and with SiteDensity::Paper.
    out_.field = model_.domain.box ? size_sites(model_, opt_).field
                                   : sample_curvature(model_, opt_.measure, n, opt_.floor_fraction);
    // Sites per unit volume at p: opt.sites * sample(p) / integral(sample).
    density_scale_ = double(opt_.sites) / out_.field.integral();
    index_edges();
    check_resolvable();
    add_corners();
    add_edge_sites();
    add_facet_sites();
    add_interior_sites();
    compact();
    return std::move(out_);
  }

 private:
  double density(const glm::dvec3& p) const { return density_scale_ * out_.field.at(p); }

  std::int32_t add_point(const glm::dvec3& p, std::int32_t cls) {
    out_.points.push_back(p);
    out_.point_class.push_back(cls);
    return static_cast<std::int32_t>(out_.points.size() - 1);
  }
  std::int32_t new_class() { return out_.num_classes++; }

  void index_edges() {
    for (const auto& f : P_.facets)
      for (std::size_t k = 0; k < f.size(); ++k) {
        const int a = f[k], b = f[(k + 1) % f.size()];
        const auto key = std::make_pair(std::min(a, b), std::max(a, b));
        if (!edge_id_.count(key)) {
          edge_id_[key] = static_cast<int>(edges_.size());
          edges_.push_back(key);
        }
      }
    ParityUnionFind corners(static_cast<int>(P_.corners.size()));
    ParityUnionFind edges(static_cast<int>(edges_.size()));
    for (const auto& pr : P_.pairings) {
      const auto& fa = P_.facets[pr.a];
      const auto& fb = P_.facets[pr.b];
      const std::size_t m = fa.size();
      for (std::size_t k = 0; k < m; ++k) {
        corners.unite(fa[k], fb[pr.corner_map[k]], 0);
        const int a0 = fa[k], a1 = fa[(k + 1) % m];
        const int b0 = fb[pr.corner_map[k]], b1 = fb[pr.corner_map[(k + 1) % m]];
        const int ea = edge_id_.at({std::min(a0, a1), std::max(a0, a1)});
        auto eb_it = edge_id_.find({std::min(b0, b1), std::max(b0, b1)});
        if (eb_it == edge_id_.end())
          throw std::invalid_argument("pairing of facets " + std::to_string(pr.a) + " and " +
                                      std::to_string(pr.b) + " does not map sides to sides");
        const int rel = (a0 < a1) != (b0 < b1);
        if (!edges.unite(ea, eb_it->second, rel))
          throw std::invalid_argument("the facet pairings identify an edge of P with itself reversed");
      }
    }
    corner_root_.resize(P_.corners.size());
    for (std::size_t c = 0; c < P_.corners.size(); ++c) corner_root_[c] = corners.find(int(c)).first;
    edge_root_.resize(edges_.size());
    edge_flip_.resize(edges_.size());
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      auto [r, p] = edges.find(int(e));
      edge_root_[e] = r;
      edge_flip_[e] = p;
    }
  }

  // The sites the corners, edges and facets will take at this density, predicted by
  // quadrature (no random numbers drawn, so the mesh of a seed is unchanged): on a thin box
  // they alone can outnumber --sites many times over (a slab 1e-4 thick: 188,824 sites for
  // 600), and below the spacing of the sites an axis cannot be resolved at all.
  double predicted_boundary_sites() const {
    double total = static_cast<double>(P_.corners.size());
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      if (edge_root_[e] != static_cast<int>(e)) continue;  // counted once per class
      const glm::dvec3 a = P_.corners[edges_[e].first], b = P_.corners[edges_[e].second];
      const int steps = 64;
      for (int k = 0; k < steps; ++k)
        total += kEdgeFactor * std::cbrt(density(a + (b - a) * ((k + 0.5) / steps))) * glm::length(b - a) / steps;
    }
    for (std::size_t f = 0; f < P_.facets.size(); ++f) {
      const std::vector<int>& c = P_.facets[f];
      for (std::size_t k = 1; k + 1 < c.size(); ++k) {
        const glm::dvec3 o = P_.corners[c[0]], u = P_.corners[c[k]] - o, v = P_.corners[c[k + 1]] - o;
        const double area = 0.5 * glm::length(glm::cross(u, v));
        const int n = 8;
        double mean = 0.0;
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) {
            double s = (i + 0.5) / n, t = (j + 0.5) / n;
            if (s + t > 1.0) s = 1.0 - s, t = 1.0 - t;
            mean += std::pow(density(o + s * u + t * v), 2.0 / 3.0) / (n * n);
          }
        total += kFacetFactor * mean * area;
      }
    }
    return total;
  }

  void check_resolvable() {
    const double boundary = predicted_boundary_sites();
    if (std::isfinite(boundary) && boundary <= static_cast<double>(opt_.sites)) return;
    refuse_unresolvable(P_, boundary, opt_.sites);
  }

  void add_corners() {
    std::map<int, std::int32_t> cls;
    for (std::size_t c = 0; c < P_.corners.size(); ++c) {
      auto it = cls.find(corner_root_[c]);
      if (it == cls.end()) it = cls.emplace(corner_root_[c], new_class()).first;
      add_point(P_.corners[c], it->second);
    }
    out_.corners = static_cast<std::int64_t>(P_.corners.size());
  }

  void add_edge_sites() {
    edge_points_.resize(edges_.size());
    std::map<int, std::vector<double>> params;            // edge class root -> parameters
    std::map<int, std::vector<std::int32_t>> classes;
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      const int root = edge_root_[e];
      if (!params.count(root)) {
        // Jittered quantiles of density^(1/3) along the root edge.
        const glm::dvec3 a = P_.corners[edges_[root].first], b = P_.corners[edges_[root].second];
        const int steps = 256;
        std::vector<double> cdf(steps + 1, 0.0);
        for (int s = 0; s < steps; ++s)
          cdf[s + 1] = cdf[s] + kEdgeFactor * std::cbrt(density(a + (b - a) * ((s + 0.5) / steps))) *
                                    glm::length(b - a) / steps;
        const int count = static_cast<int>(std::lround(cdf[steps]));
        std::vector<double> ts;
        for (int k = 0; k < count; ++k) {
          const double target = (k + 0.5 + 0.5 * (rng_.uniform() - 0.5)) / (count + 0.0) * cdf[steps];
          const int s = static_cast<int>(std::upper_bound(cdf.begin(), cdf.end(), target) - cdf.begin()) - 1;
          const double frac = (target - cdf[s]) / std::max(cdf[s + 1] - cdf[s], 1e-300);
          ts.push_back(std::clamp((s + frac) / steps, 1e-6, 1.0 - 1e-6));
        }
        std::sort(ts.begin(), ts.end());
        ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
        std::vector<std::int32_t> cls;
        for (std::size_t k = 0; k < ts.size(); ++k) cls.push_back(new_class());
        params[root] = ts;
        classes[root] = cls;
      }
      const auto& ts = params[root];
      const auto& cls = classes[root];
      const glm::dvec3 a = P_.corners[edges_[e].first], b = P_.corners[edges_[e].second];
      // Points in order from edges_[e].first to .second.
      for (std::size_t k = 0; k < ts.size(); ++k) {
        const std::size_t j = edge_flip_[e] ? ts.size() - 1 - k : k;
        const double t = edge_flip_[e] ? 1.0 - ts[j] : ts[j];
        edge_points_[e].push_back(add_point(a + (b - a) * t, cls[j]));
      }
      out_.on_edges += static_cast<std::int64_t>(ts.size());
    }
  }

  // Points of side corner a -> corner b of a facet, in that direction.
  std::vector<std::int32_t> side(int a, int b) const {
    std::vector<std::int32_t> pts = edge_points_[edge_id_.at({std::min(a, b), std::max(a, b)})];
    if (a > b) std::reverse(pts.begin(), pts.end());
    return pts;
  }

  void add_facet_sites() {
    std::vector<int> paired_with(P_.facets.size(), -1);
    std::vector<const PolyhedralModel::Pairing*> pairing_of(P_.facets.size(), nullptr);
    for (const auto& pr : P_.pairings) {
      paired_with[pr.a] = pr.b;
      paired_with[pr.b] = pr.a;
      pairing_of[pr.a] = &pr;
    }
    for (std::size_t f = 0; f < P_.facets.size(); ++f) {
      if (paired_with[f] >= 0 && !pairing_of[f]) continue;  // handled with its partner
      mesh_facet(int(f), pairing_of[f]);
    }
  }

  // Facet sites on facet fa (and its partner), one shared 2D triangulation, placed on both.
  void mesh_facet(int fa, const PolyhedralModel::Pairing* pr) {
    std::vector<int> ca = P_.facets[fa];
    std::vector<int> map(ca.size());
    std::iota(map.begin(), map.end(), 0);
    if (pr) map = pr->corner_map;
    const std::vector<int>* cb = pr ? &P_.facets[pr->b] : nullptr;
    // A 2D frame in facet fa; corners made counter-clockwise in it.
    const glm::dvec3 o = P_.corners[ca[0]];
    const glm::dvec3 u = glm::normalize(P_.corners[ca[1]] - o);
    const glm::dvec3 w = glm::cross(P_.facet_normal(fa), u);
    auto to2d = [&](const glm::dvec3& p) { return glm::dvec2(glm::dot(p - o, u), glm::dot(p - o, w)); };
    double area2 = 0.0;
    for (std::size_t k = 0; k < ca.size(); ++k) {
      const glm::dvec2 p = to2d(P_.corners[ca[k]]), q = to2d(P_.corners[ca[(k + 1) % ca.size()]]);
      area2 += p.x * q.y - p.y * q.x;
    }
    if (area2 < 0.0) {
      std::reverse(ca.begin(), ca.end());
      std::reverse(map.begin(), map.end());
    }
    const std::size_t m = ca.size();
    auto corner_b = [&](std::size_t k) { return (*cb)[map[k]]; };
    // Facet sites: fan triangle (0, k, k+1) by area, uniform barycentric, accepted with
    // probability density^(2/3) / max.
    std::vector<double> fan_area(m - 2);
    double total = 0.0;
    for (std::size_t k = 1; k + 1 < m; ++k)
      total += fan_area[k - 1] = 0.5 * glm::length(glm::cross(P_.corners[ca[k]] - P_.corners[ca[0]],
                                                           P_.corners[ca[k + 1]] - P_.corners[ca[0]]));
    auto fan_point = [&](std::size_t k, const glm::dvec3& l, bool on_b) {
      auto c = [&](std::size_t i) { return P_.corners[on_b ? corner_b(i) : ca[i]]; };
      return l.x * c(0) + l.y * c(k) + l.z * c(k + 1);
    };
    double count_f = 0.0, max_rho = 0.0;
    const int probes = 512;
    for (int s = 0; s < probes; ++s) {
      const double r = std::pow(density(random_in_fan(fan_area, total, fan_point)), 2.0 / 3.0);
      count_f += r;
      max_rho = std::max(max_rho, r);
    }
    const std::int64_t count = std::llround(kFacetFactor * count_f / probes * total);
    // Points of the shared triangulation, indexed locally: corners, sides, then facet sites.
    std::vector<glm::dvec2> pts2;
    std::vector<std::int32_t> on_a, on_b;  // global point ids on facet a and on facet b
    auto local = [&](std::int32_t ga, std::int32_t gb) {
      pts2.push_back(to2d(out_.points[ga]));
      on_a.push_back(ga);
      on_b.push_back(gb);
      return static_cast<int>(pts2.size() - 1);
    };
    std::vector<int> corners2(m);
    for (std::size_t k = 0; k < m; ++k) corners2[k] = local(ca[k], cb ? corner_b(k) : -1);
    std::vector<std::vector<int>> sides(m);
    for (std::size_t k = 0; k < m; ++k) {
      const auto sa = side(ca[k], ca[(k + 1) % m]);
      const auto sb = cb ? side(corner_b(k), corner_b((k + 1) % m)) : std::vector<std::int32_t>();
      for (std::size_t j = 0; j < sa.size(); ++j) sides[k].push_back(local(sa[j], cb ? sb[j] : -1));
    }
    std::vector<int> interior;
    for (std::int64_t s = 0; s < count; ++s) {
      std::size_t k;
      glm::dvec3 l;
      glm::dvec3 p;
      do {
        pick_fan(fan_area, total, k, l);
        p = fan_point(k, l, false);
      } while (rng_.uniform() * max_rho > std::pow(density(p), 2.0 / 3.0));
      const std::int32_t cls = new_class();
      const std::int32_t ga = add_point(p, cls);
      const std::int32_t gb = cb ? add_point(fan_point(k, l, true), cls) : -1;
      interior.push_back(local(ga, gb));
    }
    PolygonTriangulation tri = triangulate_convex_polygon(pts2, corners2, sides, interior);
    for (int d : tri.dropped) {
      removed_.push_back(on_a[d]);
      if (cb) removed_.push_back(on_b[d]);
    }
    out_.on_facets += (count - static_cast<std::int64_t>(tri.dropped.size())) * (cb ? 2 : 1);
    for (const auto& t : tri.triangles) {
      const std::int32_t k = static_cast<std::int32_t>(out_.boundary_triangles.size());
      out_.boundary_triangles.push_back({on_a[t[0]], on_a[t[1]], on_a[t[2]]});
      out_.partner.push_back(cb ? k + 1 : -1);
      if (!cb) continue;
      out_.boundary_triangles.push_back({on_b[t[0]], on_b[t[1]], on_b[t[2]]});
      out_.partner.push_back(k);
      check_congruent(out_.boundary_triangles[k], out_.boundary_triangles[k + 1], fa, pr->b);
    }
  }

  void check_congruent(const std::array<std::int32_t, 3>& a, const std::array<std::int32_t, 3>& b,
                       int fa, int fb) const {
    for (int i = 0; i < 3; ++i) {
      const double la = glm::length(out_.points[a[(i + 1) % 3]] - out_.points[a[i]]);
      const double lb = glm::length(out_.points[b[(i + 1) % 3]] - out_.points[b[i]]);
      if (std::abs(la - lb) > 1e-9 * (1.0 + la))
        throw std::runtime_error("the triangulations of identified facets " + std::to_string(fa) +
                                 " and " + std::to_string(fb) + " are not congruent (the "
                                 "identification is not an isometry)");
    }
  }

  void pick_fan(const std::vector<double>& area, double total, std::size_t& k, glm::dvec3& l) {
    double r = rng_.uniform() * total;
    k = 1;
    while (k < area.size() && r >= area[k - 1]) r -= area[k++ - 1];
    double s = rng_.uniform(), t = rng_.uniform();
    if (s + t > 1.0) s = 1.0 - s, t = 1.0 - t;
    l = glm::dvec3(1.0 - s - t, s, t);
  }

  template <class FanPoint>
  glm::dvec3 random_in_fan(const std::vector<double>& area, double total, const FanPoint& fp) {
    std::size_t k;
    glm::dvec3 l;
    pick_fan(area, total, k, l);
    return fp(k, l, false);
  }

  void add_interior_sites() {
    const std::int64_t boundary = static_cast<std::int64_t>(out_.points.size());
    const std::int64_t want = std::max<std::int64_t>(opt_.sites - boundary, 0);
    const CurvatureField& f = out_.field;
    std::vector<double> cdf(f.sample.size());
    std::partial_sum(f.sample.begin(), f.sample.end(), cdf.begin());
    glm::dvec3 lo, hi;
    P_.bounding_box(lo, hi);
    const double margin = 1e-6 * glm::length(hi - lo);
    std::int64_t draws = 0;
    for (std::int64_t s = 0; s < want; ++s) {
      glm::dvec3 p;
      do {
        const double r = rng_.uniform() * cdf.back();
        const std::size_t node = std::min<std::size_t>(
            std::upper_bound(cdf.begin(), cdf.end(), r) - cdf.begin(), cdf.size() - 1);
        const std::size_t x = node % f.n, y = (node / f.n) % f.n, z = node / (std::size_t(f.n) * f.n);
        p = f.lo + f.cell * glm::dvec3(x + rng_.uniform(), y + rng_.uniform(), z + rng_.uniform());
        // A site is found in a few draws when the box is resolvable (check_resolvable); a
        // bound instead of a loop that could spin for ever.
        if (++draws > 1000 * (want + 1))
          throw std::invalid_argument("no site lands inside the box's margin: an axis is too thin to mesh");
      } while (P_.inside_distance(p) <= margin);
      add_point(p, new_class());
    }
    out_.interior = want;
  }

  // Drops points the facet triangulation left out, renumbering points and classes densely.
  void compact() {
    if (removed_.empty()) return;
    std::vector<char> gone(out_.points.size(), 0);
    for (auto r : removed_) gone[r] = 1;
    std::vector<std::int32_t> new_id(out_.points.size(), -1), new_cls(out_.num_classes, -1);
    std::vector<glm::dvec3> pts;
    std::vector<std::int32_t> cls;
    std::int32_t classes = 0;
    for (std::size_t i = 0; i < out_.points.size(); ++i) {
      if (gone[i]) continue;
      new_id[i] = static_cast<std::int32_t>(pts.size());
      pts.push_back(out_.points[i]);
      std::int32_t& c = new_cls[out_.point_class[i]];
      if (c < 0) c = classes++;
      cls.push_back(c);
    }
    for (auto& t : out_.boundary_triangles)
      for (auto& v : t) v = new_id[v];
    out_.points = std::move(pts);
    out_.point_class = std::move(cls);
    out_.num_classes = classes;
  }

  const Model& model_;
  const PolyhedralModel& P_;
  SiteOptions opt_;
  Rng rng_;
  SiteSet out_;
  double density_scale_ = 1.0;
  std::map<std::pair<int, int>, int> edge_id_;
  std::vector<std::pair<int, int>> edges_;
  std::vector<int> corner_root_, edge_root_, edge_flip_;
  std::vector<std::vector<std::int32_t>> edge_points_;
  std::vector<std::int32_t> removed_;
};

}  // namespace

SiteSet generate_sites(const Model& model, const SiteOptions& options) {
  return SiteBuilder(model, options).build();
}

}  // namespace hs
