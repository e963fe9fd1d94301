// Renumbering for locality: vertices along a Hilbert curve, tetrahedra sorted by their
// vertices. A slice touches the tetrahedra near one level set; with this order they sit close
// together in memory (about 12x faster than a shuffled mesh on this machine).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "complex/complex.h"

namespace hs {

// Index of p along a 4D Hilbert curve over the box [lo, hi], 16 bits per axis.
std::uint64_t hilbert_key4(const glm::dvec4& p, const glm::dvec4& lo, const glm::dvec4& hi);

// new_id[old] for every vertex, ordering them along the Hilbert curve of their R^4 positions
// (ties broken by old id, so the order is deterministic).
std::vector<std::int32_t> hilbert_vertex_order(const std::vector<glm::dvec4>& positions);

// order[new] = old tetrahedron: sorted by the smallest vertex id, then the next ones.
std::vector<std::int64_t> tet_order_by_vertices(const std::vector<std::int32_t>& tet_vertices);

// Applies the locality order (Hilbert vertices, tetrahedra sorted by vertex) to a complex
// given by positions and tet_vertices, before gluing; `tet_payload` arrays (4 per tet) are
// permuted along with the tetrahedra, and tet_order (when given) receives order[new] = old.
void renumber_for_locality(TetComplex& c, std::vector<std::vector<std::int32_t>*> tet_payload = {},
                           std::vector<std::int64_t>* tet_order = nullptr);

}  // namespace hs
