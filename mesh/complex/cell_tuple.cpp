#include "complex/cell_tuple.h"

#include "common/tnext.h"
#include "common/tables.h"

namespace hs {

CellTuple tnext(const TetComplex& c, CellTuple a) {
  hs_cell_tuple in{a.tet, a.labels.code()};
  // Perm is one byte with the same layout as the kernels' code, so the arrays alias safely.
  const auto* pmt = reinterpret_cast<const hs_uchar*>(c.pmt.data());
  hs_cell_tuple out = hs_tnext(in, c.adj.data(), pmt);
  return CellTuple{out.tet, Perm::from_code(static_cast<std::uint8_t>(out.perm))};
}

// The kernels' tables, so host and device name edges alike.
int local_edge_index(int a, int b) { return HS_EDGE_OF[a][b] == 255 ? -1 : HS_EDGE_OF[a][b]; }

Perm edge_tuple_labels(int e) { return Perm::from_code(HS_EDGE_TUPLE[e]); }

}  // namespace hs
