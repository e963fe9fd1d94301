// The complex in the engine's resident form, as the complex file holds it (docs/DESIGN.md,
// "The complex file"): the gluings packed one word per facet and the edge owners.
#pragma once

#include <cstdint>
#include <vector>

#include "complex/complex.h"
#include "complex/validate.h"

namespace hs {

// One word per facet, (neighbour << 5) | permutation index, HS_GLUE_BOUNDARY on a boundary
// facet (kernels/common/tnext.h). Throws std::length_error beyond 2^27 tetrahedra.
std::vector<std::uint32_t> pack_gluings(const TetComplex& c);

// The device form of c with its gluings packed into `glue` (pack_gluings(c)), views of both:
// position, normal4, param and owner masks where c has them.
DeviceArrays device_arrays(const TetComplex& c, const std::vector<std::uint32_t>& glue);

// Per tetrahedron, bit e set when it owns its local edge e: it is the first tetrahedron of
// the edge's ring in tetrahedron order (every ring walked once with tnext, kernels/common/ring.h,
// on `threads` threads, 0: every hardware thread; complex/ring_pass.h). The same masks whatever
// the thread count. Precondition: the gluings pass the structural check (complex/validate.h),
// so every walk is a cycle or a path on tetrahedra that hold the edge. Throws std::logic_error
// on a ring longer than 6T (a broken precondition).
std::vector<std::uint8_t> edge_owner_masks(std::int64_t tets, const std::uint32_t* glue, unsigned threads = 0);

}  // namespace hs
