// Renumbering for locality: vertices along a Hilbert curve, tetrahedra sorted by their
// vertices. A slice touches the tetrahedra near one level set; with this order they sit close
// together in memory (about 12x faster than a shuffled mesh on this machine).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "complex/complex.h"
#include "files/threads.h"

namespace hs {

// Index of p along a 4D Hilbert curve over the box [lo, hi], 16 bits per axis.
std::uint64_t hilbert_key4(const glm::dvec4& p, const glm::dvec4& lo, const glm::dvec4& hi);

// new_id[old] for every vertex, ordering them along the Hilbert curve of their R^4 positions
// (ties broken by old id, so the order is deterministic).
std::vector<std::int32_t> hilbert_vertex_order(const std::vector<glm::dvec4>& positions);

// Four vertex or point ids of a tetrahedron.
using Quad = std::array<std::int32_t, 4>;

// Sorts items[0 .. m) into `sorted` (room for m) by operator<, where first_id(item) in
// [0, ids) is the most significant part of the order: a counting sort by it (one pass; a
// bucket holds about six tetrahedra of a Delaunay mesh), then each bucket by insertion (stable)
// on `threads` threads; the result does not depend on the count.
template <class Item, class FirstId>
void bucket_sort(const Item* items, std::size_t m, std::size_t ids, FirstId first_id, Item* sorted, unsigned threads) {
  threads = std::max(1u, threads);
  std::vector<std::int64_t> start(ids + 1, 0);
  for (std::size_t t = 0; t < m; ++t) ++start[static_cast<std::size_t>(first_id(items[t])) + 1];
  for (std::size_t p = 0; p < ids; ++p) start[p + 1] += start[p];
  {
    std::vector<std::int64_t> next(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < m; ++t) sorted[next[static_cast<std::size_t>(first_id(items[t]))]++] = items[t];
  }
  on_threads(threads, [&](unsigned k) {
    for (std::size_t p = ids * k / threads; p < ids * (k + 1) / threads; ++p)
      for (std::int64_t i = start[p] + 1; i < start[p + 1]; ++i) {
        const Item x = sorted[i];
        std::int64_t j = i;
        for (; j > start[p] && x < sorted[j - 1]; --j) sorted[j] = sorted[j - 1];
        sorted[j] = x;
      }
  });
}

// order[new] = old tetrahedron: sorted by the smallest vertex id, then the next ones (ties by
// old index), on every hardware thread.
std::vector<std::int64_t> tet_order_by_vertices(const std::vector<std::int32_t>& tet_vertices);

// Applies the locality order (Hilbert vertices, tetrahedra sorted by vertex) to a complex
// given by positions and tet_vertices, before gluing; `tet_payload` arrays (4 per tet) are
// permuted along with the tetrahedra, and tet_order (when given) receives order[new] = old.
void renumber_for_locality(TetComplex& c, std::vector<std::vector<std::int32_t>*> tet_payload = {},
                           std::vector<std::int64_t>* tet_order = nullptr);

}  // namespace hs
