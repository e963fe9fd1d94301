// Cell-tuples on the host: the C++ face of kernels/common/tnext.h (docs/DESIGN.md,
// "Cell-tuples and tnext").
#pragma once

#include <cstdint>

#include "complex/complex.h"

namespace hs {

// A cell-tuple (t, p0, p1, p2, p3): vertex p0, edge p0p1, facet p0p1p2 of tetrahedron t.
struct CellTuple {
  std::int32_t tet;
  Perm labels;  // labels[k] == p_k
  friend bool operator==(CellTuple a, CellTuple b) { return a.tet == b.tet && a.labels == b.labels; }
};

// The next tetrahedron around edge p0p1, across facet p0p1p2 (tnext with the corrected order
// of the last two labels). Precondition: a.tet is valid; when facet p3 of it is a boundary
// facet the result has tet == -1.
CellTuple tnext(const TetComplex& c, CellTuple a);

// Local edge index 0..5 of labels a != b (docs/DESIGN.md, "Numbering"); -1 when a == b.
int local_edge_index(int a, int b);
// Cell-tuple labels (a, b, c, d) whose edge p0p1 is local edge e, 0 <= e < 6.
Perm edge_tuple_labels(int e);

}  // namespace hs
