#include "engine/surface.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "complex/union_find.h"

namespace hs {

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
  r.euler = r.vertices - r.edges + r.faces;
  DisjointSets sets(static_cast<std::int64_t>(s.num_vertices()));
  for (std::size_t f = 0; f < s.num_triangles(); ++f)
    for (int i = 1; i < 3; ++i) sets.unite(s.triangles[3 * f], s.triangles[3 * f + i]);
  r.components = sets.count();
  return r;
}

}  // namespace hs
