#include "engine/surface.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "complex/union_find.h"

namespace hs {

namespace {

// Whether a manifold triangle mesh can be rewound consistently: a 2-colouring (keep or flip)
// of the triangles, two triangles across an edge traversing it in opposite directions once
// colours are applied.
bool orientable_surface(const Surface& s) {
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
          return false;
        }
      }
    }
  }
  return true;
}

}  // namespace

SurfaceTopology analyze(const Surface& s) {
  SurfaceTopology r;
  r.vertices = static_cast<std::int64_t>(s.num_vertices());
  r.faces = static_cast<std::int64_t>(s.num_triangles());
  for (const std::uint32_t v : s.triangles)
    if (v >= s.num_vertices())
      throw std::logic_error("surface triangle names vertex " + std::to_string(v) + " of " +
                             std::to_string(s.num_vertices()));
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
  r.orientable = r.manifold && (r.oriented || orientable_surface(s));
  r.euler = r.vertices - r.edges + r.faces;
  DisjointSets sets(static_cast<std::int64_t>(s.num_vertices()));
  for (std::size_t f = 0; f < s.num_triangles(); ++f)
    for (int i = 1; i < 3; ++i) sets.unite(s.triangles[3 * f], s.triangles[3 * f + i]);
  r.components = sets.count();
  return r;
}

}  // namespace hs
