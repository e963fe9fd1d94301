#include "engine/surface.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "complex/union_find.h"

namespace hs {

namespace {

// Whether each component of a manifold triangle mesh can be rewound consistently: a
// 2-colouring (keep or flip) of its triangles, two triangles across an edge traversing it in
// opposite directions once colours are applied. component[f] numbers triangle f's component.
std::vector<char> orientable_components(const Surface& s, const std::vector<std::int64_t>& component,
                                        std::int64_t count) {
  struct Use {
    std::uint64_t edge;
    std::uint32_t tri;
    std::uint8_t forward;  // traverses the edge from its lower vertex to its higher one
  };
  std::vector<Use> uses;
  uses.reserve(s.triangles.size());
  for (std::size_t f = 0; f < s.num_triangles(); ++f)
    for (int i = 0; i < 3; ++i) {
      const std::uint64_t a = s.triangles[3 * f + i], b = s.triangles[3 * f + (i + 1) % 3];
      uses.push_back({a < b ? (a << 32) | b : (b << 32) | a, static_cast<std::uint32_t>(f), a < b ? std::uint8_t(1) : std::uint8_t(0)});
    }
  std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) { return x.edge < y.edge; });
  // Neighbours across interior edges, with whether the pair must differ in colour.
  std::vector<std::vector<std::pair<std::uint32_t, std::uint8_t>>> across(s.num_triangles());
  for (std::size_t k = 0; k + 1 < uses.size(); ++k)
    if (uses[k].edge == uses[k + 1].edge) {
      const std::uint8_t differ = uses[k].forward == uses[k + 1].forward;
      across[uses[k].tri].push_back({uses[k + 1].tri, differ});
      across[uses[k + 1].tri].push_back({uses[k].tri, differ});
    }
  std::vector<char> ok(static_cast<std::size_t>(count), 1);
  std::vector<std::int8_t> colour(s.num_triangles(), -1);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t root = 0; root < colour.size(); ++root) {
    if (colour[root] >= 0) continue;
    colour[root] = 0;
    queue.assign(1, root);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::uint32_t f = queue[head];
      for (const auto& [g, differ] : across[f]) {
        const std::int8_t want = static_cast<std::int8_t>(colour[f] ^ differ);
        if (colour[g] < 0) {
          colour[g] = want;
          queue.push_back(g);
        } else if (colour[g] != want) {
          ok[static_cast<std::size_t>(component[root])] = 0;
        }
      }
    }
  }
  return ok;
}

void check_vertex_ids(const Surface& s) {
  for (const std::uint32_t v : s.triangles)
    if (v >= s.num_vertices())
      throw std::logic_error("surface triangle names vertex " + std::to_string(v) + " of " +
                             std::to_string(s.num_vertices()));
}

}  // namespace

SurfaceTopology analyze(const Surface& s) {
  SurfaceTopology r;
  r.vertices = static_cast<std::int64_t>(s.num_vertices());
  r.faces = static_cast<std::int64_t>(s.num_triangles());
  check_vertex_ids(s);
  // Directed edges, sorted: each undirected edge must appear once in each direction.
  std::vector<std::uint64_t> directed;
  directed.reserve(s.triangles.size());
  for (std::size_t f = 0; f < s.num_triangles(); ++f)
    for (int i = 0; i < 3; ++i) {
      const std::uint64_t a = s.triangles[3 * f + i], b = s.triangles[3 * f + (i + 1) % 3];
      directed.push_back((a << 32) | b);
    }
  std::vector<std::uint64_t> undirected(directed.size());
  std::transform(directed.begin(), directed.end(), undirected.begin(), [](std::uint64_t e) {
    const std::uint64_t a = e >> 32, b = e & 0xFFFFFFFFu;
    return a < b ? e : (b << 32) | a;
  });
  std::sort(directed.begin(), directed.end());
  std::sort(undirected.begin(), undirected.end());
  r.watertight = true;
  r.manifold = true;
  std::vector<std::uint64_t> boundary;
  for (std::size_t i = 0; i < undirected.size();) {
    std::size_t j = i;
    while (j < undirected.size() && undirected[j] == undirected[i]) ++j;
    if (j - i != 2) r.watertight = false;
    if (j - i > 2) r.manifold = false;
    if (j - i == 1) boundary.push_back(undirected[i]);
    ++r.edges;
    i = j;
  }
  r.oriented = r.manifold && std::adjacent_find(directed.begin(), directed.end()) == directed.end();
  r.boundary_edges = static_cast<std::int64_t>(boundary.size());
  if (!boundary.empty()) {
    DisjointSets curves(static_cast<std::int64_t>(s.num_vertices()));
    std::vector<char> on(s.num_vertices(), 0);
    for (const std::uint64_t e : boundary) {
      const std::int64_t a = static_cast<std::int64_t>(e >> 32), b = static_cast<std::int64_t>(e & 0xFFFFFFFFu);
      curves.unite(a, b);
      on[a] = on[b] = 1;
    }
    for (std::size_t v = 0; v < on.size(); ++v)
      r.boundary_curves += on[v] && curves.find(static_cast<std::int64_t>(v)) == static_cast<std::int64_t>(v);
  }
  if (r.manifold && !r.oriented) {
    const std::vector<std::int64_t> one(s.num_triangles(), 0);
    r.orientable = orientable_components(s, one, 1)[0] != 0;
  } else {
    r.orientable = r.manifold;
  }
  r.euler = r.vertices - r.edges + r.faces;
  DisjointSets sets(static_cast<std::int64_t>(s.num_vertices()));
  for (std::size_t f = 0; f < s.num_triangles(); ++f)
    for (int i = 1; i < 3; ++i) sets.unite(s.triangles[3 * f], s.triangles[3 * f + i]);
  r.components = sets.count();
  return r;
}

}  // namespace hs

namespace hs {

std::string ComponentTopology::name() const {
  if (!manifold) return "non-manifold";
  const std::string g = std::to_string(genus), b = std::to_string(boundary_curves);
  if (orientable) {
    if (boundary_curves == 0) return genus == 0 ? "sphere" : genus == 1 ? "torus" : "genus-" + g + " surface";
    if (genus == 0) return boundary_curves == 1 ? "disc" : boundary_curves == 2 ? "annulus" : "sphere with " + b + " holes";
    return "genus-" + g + " surface with " + b + " holes";
  }
  if (boundary_curves == 0) return genus == 1 ? "projective plane" : genus == 2 ? "Klein bottle" : g + " cross-caps";
  if (genus == 1 && boundary_curves == 1) return "Moebius band";
  return g + " cross-caps with " + b + " holes";
}

namespace {

// Disjoint sets of triangles with the parity of each to its representative: uniting f and g
// with `differ` says their colours (keep or flip) must differ; a contradiction is an
// orientation-reversing loop.
class ParitySets {
 public:
  explicit ParitySets(std::size_t n) : parent_(n), parity_(n, 0) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
  }
  // The representative of x, with x's parity to it in `parity`.
  std::uint32_t find(std::uint32_t x, std::uint8_t& parity) {
    std::uint8_t p = 0;
    std::uint32_t r = x;
    while (parent_[r] != r) {
      p ^= parity_[r];
      r = parent_[r];
    }
    // Path compression, keeping parities to the root.
    std::uint8_t q = p;
    while (parent_[x] != r) {
      const std::uint32_t next = parent_[x];
      const std::uint8_t px = parity_[x];
      parent_[x] = r;
      parity_[x] = q;
      q ^= px;
      x = next;
    }
    parity = p;
    return r;
  }
  // False when f and g are already joined with the other parity.
  bool unite(std::uint32_t f, std::uint32_t g, std::uint8_t differ) {
    std::uint8_t pf = 0, pg = 0;
    const std::uint32_t a = find(f, pf), b = find(g, pg);
    if (a == b) return (pf ^ pg) == differ;
    const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
    parent_[hi] = lo;
    parity_[hi] = static_cast<std::uint8_t>(pf ^ pg ^ differ);
    return true;
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint8_t> parity_;
};

}  // namespace

// Linear time, no per-triangle allocation: the timeline calls it once per interval on
// sections of a hundred thousand triangles and more. Edges are bucketed by their lower vertex
// (a counting sort) and matched within each bucket.
std::vector<ComponentTopology> analyze_components(const Surface& s) {
  check_vertex_ids(s);
  const std::size_t V = s.num_vertices(), F = s.num_triangles();
  BasicDisjointSets<std::int32_t> sets(static_cast<std::int64_t>(V));
  for (std::size_t f = 0; f < F; ++f)
    for (int i = 1; i < 3; ++i) sets.unite(s.triangles[3 * f], s.triangles[3 * f + i]);
  // Components numbered by their smallest vertex (the representative), vertices in no
  // triangle left out.
  std::vector<char> used(V, 0);
  for (const std::uint32_t v : s.triangles) used[v] = 1;
  std::vector<std::int64_t> of_root(V, -1);
  std::vector<ComponentTopology> parts;
  for (std::size_t v = 0; v < V; ++v) {
    if (!used[v]) continue;
    const std::int64_t r = sets.find(static_cast<std::int64_t>(v));
    if (of_root[r] < 0) {
      of_root[r] = static_cast<std::int64_t>(parts.size());
      parts.emplace_back();
    }
    ++parts[of_root[r]].vertices;
  }
  const auto component = [&](std::uint32_t v) { return of_root[sets.find(v)]; };
  for (std::size_t f = 0; f < F; ++f) ++parts[component(s.triangles[3 * f])].faces;
  // Edge uses bucketed by lower vertex: (higher vertex << 32) | (triangle << 1) | forward.
  std::vector<std::uint32_t> begin(V + 1, 0);
  for (std::size_t f = 0; f < F; ++f)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = s.triangles[3 * f + i], b = s.triangles[3 * f + (i + 1) % 3];
      ++begin[std::min(a, b) + 1];
    }
  for (std::size_t v = 0; v < V; ++v) begin[v + 1] += begin[v];
  std::vector<std::uint64_t> uses(3 * F);
  {
    std::vector<std::uint32_t> next(begin.begin(), begin.end() - 1);
    for (std::size_t f = 0; f < F; ++f)
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t a = s.triangles[3 * f + i], b = s.triangles[3 * f + (i + 1) % 3];
        const std::uint64_t forward = a < b ? 1u : 0u;
        uses[next[std::min(a, b)]++] = (std::uint64_t(std::max(a, b)) << 32) | (std::uint64_t(f) << 1) | forward;
      }
  }
  ParitySets orient(F);
  std::vector<char> reversing(parts.size(), 0);
  BasicDisjointSets<std::int32_t> curves(static_cast<std::int64_t>(V));
  std::vector<char> on_boundary(V, 0);
  bool any_boundary = false;
  for (std::size_t v = 0; v < V; ++v) {
    const auto first = uses.begin() + begin[v], last = uses.begin() + begin[v + 1];
    std::sort(first, last);  // a handful of entries
    for (auto it = first; it != last;) {
      auto jt = it;
      while (jt != last && (*jt >> 32) == (*it >> 32)) ++jt;
      const std::uint32_t b = static_cast<std::uint32_t>(*it >> 32);
      ComponentTopology& c = parts[component(b)];
      ++c.edges;
      if (jt - it > 2) c.manifold = false;
      if (jt - it == 1) {
        curves.unite(static_cast<std::int64_t>(v), b);
        on_boundary[v] = on_boundary[b] = 1;
        any_boundary = true;
      } else {
        // Consecutive uses (exactly the two of a manifold edge) must traverse it oppositely.
        for (auto u = it; u + 1 != jt; ++u) {
          const std::uint32_t f = static_cast<std::uint32_t>((*u & 0xFFFFFFFFu) >> 1);
          const std::uint32_t g = static_cast<std::uint32_t>((*(u + 1) & 0xFFFFFFFFu) >> 1);
          const std::uint8_t differ = (*u & 1u) == (*(u + 1) & 1u) ? 1 : 0;
          if (!orient.unite(f, g, differ)) reversing[component(b)] = 1;
        }
      }
      it = jt;
    }
  }
  if (any_boundary)
    for (std::size_t v = 0; v < V; ++v)
      if (on_boundary[v] && curves.find(static_cast<std::int64_t>(v)) == static_cast<std::int64_t>(v))
        ++parts[component(static_cast<std::uint32_t>(v))].boundary_curves;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    ComponentTopology& c = parts[k];
    c.euler = c.vertices - c.edges + c.faces;
    c.orientable = c.manifold && !reversing[k];
    const std::int64_t deficit = 2 - c.euler - c.boundary_curves;
    c.genus = !c.manifold ? 0 : c.orientable ? deficit / 2 : deficit;
  }
  return parts;
}

}  // namespace hs
