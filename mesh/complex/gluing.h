// Gluing tetrahedra along facets: adjacency from shared point ids, explicit facet pairings,
// and orientation of a complex without P (docs/DESIGN.md, "The tet complex").
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "complex/complex.h"
#include "files/error.h"

namespace hs {

// Three point ids in increasing order: the name of a facet whatever its labels, and its hash.
struct FacetKey {
  std::int32_t a, b, c;
  bool operator==(const FacetKey& o) const { return a == o.a && b == o.b && c == o.c; }
};
struct FacetKeyHash {
  std::size_t operator()(const FacetKey& k) const;
};
FacetKey sorted_facet_key(std::int32_t a, std::int32_t b, std::int32_t c);

// A gluing that cannot be made: `tet` is the tetrahedron (index into tet_points / 4) at fault.
struct GluingError : Error {
  enum Kind { NegativeId, RepeatedVertex, NonManifoldFacet };
  GluingError(Kind k, const std::string& what, std::int64_t t) : Error(what), kind(k), tet(t) {}
  Kind kind;
  std::int64_t tet;
};

// For each facet 4t+i, the tetrahedron sharing the same three ids of `tet_points` (-1 if none).
// A counting sort of the facets by their smallest id, then a sort of each (small) bucket: no
// hashing, O(T) memory, deterministic. Throws GluingError if an id is negative, a tetrahedron
// repeats an id, or three ids bound more than two tetrahedra (a non-manifold facet).
std::vector<std::int32_t> neighbours_by_points(const std::vector<std::int32_t>& tet_points);

// Fills adj and pmt for facets whose neighbour is given (neighbours[4t+i] >= 0): the labels
// are matched through `tet_points`, ids that are distinct within each tetrahedron and shared
// by glued facets (TetGen's point ids, or vertex ids for a simplicial complex). Facets with a
// negative neighbour become boundary facets (adj -1, pmt identity). Throws std::runtime_error
// if a neighbour does not share the facet's three ids.
void glue_by_points(TetComplex& c, const std::vector<std::int32_t>& tet_points,
                    const std::vector<std::int32_t>& neighbours);

// Glues facet fa of tetrahedron ta to facet fb of tetrahedron tb, label j of ta going to
// label s[j] of tb (s[fa] == fb); sets both directions. Throws if either facet is glued.
void glue_facets(TetComplex& c, std::int32_t ta, int fa, std::int32_t tb, int fb, Perm s);

// Orients a complex without P by breadth-first search over the gluings: each tetrahedron is
// kept or has labels 2 and 3 swapped so that every gluing permutation is odd, then the
// gluings are rebuilt from the vertex ids (so the complex must be simplicial). Throws
// std::runtime_error naming a tetrahedron when the complex is not orientable.
void orient_by_search(TetComplex& c);

}  // namespace hs
