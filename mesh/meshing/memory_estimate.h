// What meshing will need, before it starts: so that a request beyond the machine is refused
// with a figure instead of failing half-way with std::bad_alloc.
#pragma once

#include <cstdint>

#include "files/machine.h"  // available_memory_bytes, what the estimates are held against
#include "meshing/sites.h"

namespace hs {

// Peak bytes of mesh_model with these options: about 3 KiB per site (measured here: 445 MiB
// at 150,000 sites, 2,285 MiB at 800,000; TetGen's own structures are most of it), plus the
// curvature lattice (its n^3 cells: samples and the cumulative table).
std::uint64_t estimate_mesh_bytes(const SiteOptions& o);

// Peak bytes of make_sphere3(level): about 200 bytes per tetrahedron of the 16 * 8^level
// (measured here: 93 MiB at level 5, 524,288 tetrahedra), plus a base.
std::uint64_t estimate_sphere3_bytes(int level);

// The lattice edge mesh_model uses: o.lattice, or cbrt(sites / 2) within [8, 64].
int lattice_size(const SiteOptions& o);

}  // namespace hs
