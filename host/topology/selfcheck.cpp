#include "topology/selfcheck.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vector_relational.hpp>

#include "complex/union_find.h"
#include "files/machine.h"

namespace hs {

namespace {

using Key = std::array<std::int32_t, HS_DP_KEY_WORDS>;

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bits wherever size_t is smaller (WebAssembly)
    for (const std::int32_t w : k) h = (h ^ static_cast<std::uint32_t>(w)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

double triangle_area(const glm::vec4& p, const glm::vec4& q, const glm::vec4& r) {
  const glm::dvec4 u = glm::dvec4(q) - glm::dvec4(p), v = glm::dvec4(r) - glm::dvec4(p);
  const double uu = glm::dot(u, u), vv = glm::dot(v, v), uv = glm::dot(u, v);
  return 0.5 * std::sqrt(std::max(0.0, uu * vv - uv * uv));
}

}  // namespace

SelfCheckEstimate estimate_selfcheck(const TetComplex& c) {
  SelfCheckEstimate e;
  const std::int64_t T = c.num_tets();
  if (T == 0) return e;
  std::vector<glm::vec4> lo(static_cast<std::size_t>(T)), hi(static_cast<std::size_t>(T));
  for (std::int64_t t = 0; t < T; ++t) {
    const std::int32_t* v = &c.tet_vertices[4 * t];
    glm::dvec4 p0 = c.position[v[0]], a = c.position[v[1]], b = c.position[v[2]], d = c.position[v[3]];
    lo[t] = hi[t] = c.position[v[0]];
    for (int k = 1; k < 4; ++k) lo[t] = glm::min(lo[t], c.position[v[k]]), hi[t] = glm::max(hi[t], c.position[v[k]]);
    // The Gram determinant of the edge vectors: (6 volume)^2, zero when degenerate; against
    // the cube of the longest edge's square, so the test does not depend on scale.
    a -= p0, b -= p0, d -= p0;
    const double aa = glm::dot(a, a), bb = glm::dot(b, b), dd = glm::dot(d, d), ab = glm::dot(a, b),
                 ad = glm::dot(a, d), bd = glm::dot(b, d);
    const double gram = aa * (bb * dd - bd * bd) - ab * (ab * dd - bd * ad) + ad * (ab * bd - bb * ad);
    const double scale = std::max({aa, bb, dd});
    if (!(gram > 1e-12 * scale * scale * scale)) ++e.degenerate;
  }
  // A fixed sample (every k-th tetrahedron), each against all: 256 T box tests.
  const std::int64_t samples = std::min<std::int64_t>(T, 256), step = T / samples;
  double overlaps = 0;
  for (std::int64_t s = 0; s < samples; ++s) {
    const std::int64_t a = s * step;
    for (std::int64_t b = 0; b < T; ++b)
      if (b != a && glm::all(glm::lessThanEqual(lo[a], hi[b])) && glm::all(glm::lessThanEqual(lo[b], hi[a]))) ++overlaps;
  }
  e.candidate_pairs = overlaps / static_cast<double>(samples) * static_cast<double>(T) / 2.0;
  e.bytes = e.candidate_pairs * kSelfCheckBytesPerPair;
  return e;
}

SelfCheckEstimate check_selfcheck_input(const TetComplex& c, double max_pairs) {
  const SelfCheckEstimate e = estimate_selfcheck(c);
  if (e.degenerate > 0)
    throw std::invalid_argument("self-check: " + std::to_string(e.degenerate) + " of " + std::to_string(c.num_tets()) +
                                " tetrahedra have no 3-volume in R^4 (their corners are affinely dependent): where the "
                                "image is degenerate, embedded or immersed has no answer");
  if (e.candidate_pairs > max_pairs)
    throw std::invalid_argument("self-check: about " + std::to_string(std::llround(e.candidate_pairs)) +
                                " candidate pairs of tetrahedra (boxes overlapping in R^4), beyond the bound of " +
                                std::to_string(std::llround(max_pairs)) +
                                " (--max-pairs): the image is dense, and the exact tests would take about " +
                                std::to_string(std::llround(e.candidate_pairs * kSelfCheckSecondsPerPair)) + " s");
  const double available = static_cast<double>(available_memory_bytes());
  if (available > 0 && e.bytes > available)
    throw std::invalid_argument("self-check: about " + std::to_string(std::llround(e.bytes / 1048576.0)) +
                                " MiB for the double points of about " + std::to_string(std::llround(e.candidate_pairs)) +
                                " candidate pairs; this machine has " + std::to_string(std::llround(available / 1048576.0)) +
                                " MiB available");
  return e;
}

SelfCheck run_selfcheck(Engine& engine) {
  SelfCheck out;
  DoublePairs dp;
  engine.double_pairs(dp);
  const auto t0 = std::chrono::steady_clock::now();
  out.backend = engine.backend();
  out.tets = dp.tets;
  out.candidates = dp.candidates;
  out.index_bytes = dp.index_bytes;
  out.index_ms = dp.index_ms;
  out.search_ms = dp.search_ms;
  std::unordered_map<Key, std::uint32_t, KeyHash> vertex_of;
  DoublePointSurface& s = out.surface;
  for (const DoublePolygon& p : dp.polygons) {
    const auto pair = static_cast<std::int32_t>(out.pairs.size());
    out.pairs.emplace_back(p.a, p.b);
    std::vector<std::uint32_t> ids;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      const auto [it, fresh] = vertex_of.try_emplace(p.key[i], static_cast<std::uint32_t>(s.position.size()));
      if (fresh) s.position.push_back(p.x[i]);
      ids.push_back(it->second);
    }
    for (std::size_t i = 1; i + 1 < ids.size(); ++i) {
      s.triangles.insert(s.triangles.end(), {ids[0], ids[i], ids[i + 1]});
      s.triangle_pair.push_back(pair);
      out.area += triangle_area(s.position[ids[0]], s.position[ids[i]], s.position[ids[i + 1]]);
    }
  }
  Surface as_surface;
  as_surface.position = s.position;
  as_surface.triangles = s.triangles;
  out.topology = analyze(as_surface);
  out.components = analyze_components(as_surface);
  out.weld_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

CrossingCurves section_crossings(const DoublePointSurface& surface, const Hyperplane& h) {
  CrossingCurves out;
  const std::size_t V = surface.position.size();
  std::vector<float> side(V);
  for (std::size_t v = 0; v < V; ++v) {
    const glm::vec4 x = surface.position[v];
    side[v] = (h.normal.x * x.x + h.normal.y * x.y + h.normal.z * x.z + h.normal.w * x.w - h.offset) + 0.0f;
  }
  std::unordered_map<std::uint64_t, std::uint32_t> point_of;
  auto cut = [&](std::uint32_t a, std::uint32_t b) {
    if (b < a) std::swap(a, b);
    const std::uint64_t key = (std::uint64_t{a} << 32) | b;
    const auto [it, fresh] = point_of.try_emplace(key, static_cast<std::uint32_t>(out.lines.points.size()));
    if (fresh) {
      const float t = side[a] / (side[a] - side[b]);
      const glm::vec4 x = surface.position[a] + (surface.position[b] - surface.position[a]) * t;
      out.lines.points.emplace_back(glm::dot(x, h.e1), glm::dot(x, h.e2), glm::dot(x, h.e3), 0.0f);
    }
    return it->second;
  };
  for (std::size_t t = 0; t < surface.num_triangles(); ++t) {
    const std::uint32_t* v = &surface.triangles[3 * t];
    std::uint32_t ends[2];
    int n = 0;
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = v[e], b = v[(e + 1) % 3];
      if ((side[a] >= 0.0f) != (side[b] >= 0.0f)) ends[n++] = cut(a, b);
    }
    if (n == 2 && ends[0] != ends[1]) out.lines.segments.insert(out.lines.segments.end(), {ends[0], ends[1]});
  }
  const std::size_t P = out.lines.points.size();
  DisjointSets uf(static_cast<std::int64_t>(P));
  std::vector<int> degree(P, 0);
  for (std::size_t k = 0; k < out.lines.num_segments(); ++k) {
    const std::uint32_t a = out.lines.segments[2 * k], b = out.lines.segments[2 * k + 1];
    uf.unite(a, b);
    ++degree[a];
    ++degree[b];
    out.length += glm::length(glm::dvec4(out.lines.points[a]) - glm::dvec4(out.lines.points[b]));
  }
  std::map<std::int64_t, std::pair<double, bool>> curve;  // root: length, closed
  for (std::size_t p = 0; p < P; ++p) {
    auto [it, fresh] = curve.try_emplace(uf.find(static_cast<std::int64_t>(p)), 0.0, true);
    if (degree[p] != 2) it->second.second = false;
  }
  for (std::size_t k = 0; k < out.lines.num_segments(); ++k) {
    const std::uint32_t a = out.lines.segments[2 * k], b = out.lines.segments[2 * k + 1];
    curve[uf.find(a)].first += glm::length(glm::dvec4(out.lines.points[a]) - glm::dvec4(out.lines.points[b]));
  }
  std::vector<std::pair<double, bool>> sorted;
  for (const auto& [root, c] : curve) sorted.push_back(c);
  std::sort(sorted.begin(), sorted.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  out.curves = sorted.size();
  for (const auto& [length, closed] : sorted) {
    out.closed += closed ? 1 : 0;
    out.curve_length.push_back(length);
    out.curve_closed.push_back(closed);
  }
  return out;
}

std::vector<NearMiss> find_near_misses(const Surface& section, double factor, const CrossingCurves* crossings) {
  std::vector<NearMiss> out;
  const std::size_t V = section.num_vertices();
  if (V == 0 || section.triangles.empty() || !(factor > 0.0)) return out;
  // Components by shared vertices, numbered in the order of their smallest vertex.
  DisjointSets uf(static_cast<std::int64_t>(V));
  std::vector<double> edge_sum(V, 0.0);
  std::vector<int> edge_count(V, 0), used(V, 0);
  for (std::size_t t = 0; t < section.num_triangles(); ++t)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = section.triangles[3 * t + e], b = section.triangles[3 * t + (e + 1) % 3];
      uf.unite(a, b);
      const double l = glm::length(glm::dvec3(section.position[a]) - glm::dvec3(section.position[b]));
      edge_sum[a] += l, edge_sum[b] += l;
      ++edge_count[a], ++edge_count[b];
      used[a] = used[b] = 1;
    }
  std::vector<std::int64_t> component(V, -1), number(V, -1);
  std::int64_t next = 0;
  for (std::size_t v = 0; v < V; ++v) {
    if (!used[v]) continue;
    const auto r = static_cast<std::size_t>(uf.find(static_cast<std::int64_t>(v)));
    if (number[r] < 0) number[r] = next++;
    component[v] = number[r];
  }
  if (next < 2) return out;
  std::vector<double> size(V, 0.0);
  std::vector<double> sizes;
  for (std::size_t v = 0; v < V; ++v)
    if (used[v]) {
      size[v] = edge_sum[v] / edge_count[v];
      sizes.push_back(size[v]);
    }
  std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
  const double cell = std::max(1e-12, factor * sizes[sizes.size() / 2]);
  // A uniform grid of the used vertices; each vertex looks within factor times its own size.
  struct CellKey {
    std::int64_t x, y, z;
    bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct CellHash {
    std::size_t operator()(const CellKey& k) const {
      return static_cast<std::size_t>(k.x * 73856093ll ^ k.y * 19349663ll ^ k.z * 83492791ll);
    }
  };
  auto key_of = [&](const glm::vec4& p) {
    return CellKey{static_cast<std::int64_t>(std::floor(p.x / cell)), static_cast<std::int64_t>(std::floor(p.y / cell)),
                   static_cast<std::int64_t>(std::floor(p.z / cell))};
  };
  std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> grid;
  for (std::size_t v = 0; v < V; ++v)
    if (used[v]) grid[key_of(section.position[v])].push_back(static_cast<std::uint32_t>(v));
  struct Close {
    double d;
    std::uint32_t a, b;
  };
  std::vector<Close> close;
  for (std::size_t v = 0; v < V; ++v) {
    if (!used[v]) continue;
    const glm::vec4 p = section.position[v];
    const double r = factor * size[v];
    const auto reach = static_cast<std::int64_t>(std::ceil(r / cell));
    const CellKey c = key_of(p);
    for (std::int64_t dx = -reach; dx <= reach; ++dx)
      for (std::int64_t dy = -reach; dy <= reach; ++dy)
        for (std::int64_t dz = -reach; dz <= reach; ++dz) {
          const auto it = grid.find({c.x + dx, c.y + dy, c.z + dz});
          if (it == grid.end()) continue;
          for (const std::uint32_t u : it->second) {
            if (component[u] == component[v]) continue;
            const double d = glm::length(glm::dvec3(p) - glm::dvec3(section.position[u]));
            if (d < factor * 0.5 * (size[u] + size[v]) && d < r)
              close.push_back({d, std::min<std::uint32_t>(u, static_cast<std::uint32_t>(v)),
                               std::max<std::uint32_t>(u, static_cast<std::uint32_t>(v))});
          }
        }
  }
  std::sort(close.begin(), close.end(), [](const Close& x, const Close& y) {
    return x.d < y.d || (x.d == y.d && (x.a < y.a || (x.a == y.a && x.b < y.b)));
  });
  for (const Close& c : close) {
    const glm::vec4 mid = 0.5f * (section.position[c.a] + section.position[c.b]);
    const double h = 0.5 * (size[c.a] + size[c.b]);
    const std::int64_t ca = std::min(component[c.a], component[c.b]), cb = std::max(component[c.a], component[c.b]);
    bool known = false;
    for (const NearMiss& m : out)
      if (m.component_a == ca && m.component_b == cb &&
          glm::length(glm::dvec3(m.position) - glm::dvec3(mid)) < 2.0 * factor * std::max(h, m.mesh_size))
        known = true;
    if (known) continue;
    if (crossings)
      for (const glm::vec4& q : crossings->lines.points)
        if (glm::length(glm::dvec3(q) - glm::dvec3(mid)) < factor * h) known = true;
    if (known) continue;
    out.push_back({mid, c.d, h, ca, cb});
  }
  return out;
}

}  // namespace hs
