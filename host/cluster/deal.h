// How a complex's tetrahedra are dealt out to the ranks of a distributed run (docs/DESIGN.md,
// "Virtual processors on ranks"), and what each deal costs: the work a hyperplane gives each
// rank (the tetrahedra it cuts) and the ghost layer each rank must hold besides its own (the
// tetrahedra around its edges, which the routed normals and the welding read).
//
// No MPI here: these are the measurements that chose the deal, made on one machine over the
// whole complex.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "complex/validate.h"
#include "engine/hyperplane.h"

namespace hs {

// Chunks of `chunk` consecutive tetrahedra in the file's order (which is spatial: tetrahedra
// sorted by their smallest vertex, vertices in locality order), chunk c to rank c % ranks
// (round robin); or, with chunk = ceil(T / ranks), one compact block per rank.
struct Deal {
  std::int64_t tets = 0;
  int ranks = 1;
  std::int64_t chunk = 1;

  int rank_of(std::int64_t t) const { return static_cast<int>((t / chunk) % ranks); }
  // The rank's tetrahedra as ranges [first, second) in order.
  std::vector<std::pair<std::int64_t, std::int64_t>> ranges(int rank) const;
  std::int64_t tets_of(int rank) const;
};

// The default chunk of the round-robin deal: 4096 tetrahedra (about 600 vertices: a ball a few
// edges across), chosen by the measurements in docs/DESIGN.md, "Virtual processors on ranks"
// (the best balance of those measured, for a ghost layer about as large as the rank's own).
inline constexpr std::int64_t kDealChunk = 4096;
// The chunk a run deals with: kDealChunk, smaller where that would leave a rank fewer than 16
// chunks (at most T / (16 N), at least 64 tetrahedra), so that a small complex, or a large
// number of ranks, still spreads every hyperplane's cut over all of them.
std::int64_t default_chunk(std::int64_t tets, int ranks);

// Round robin in chunks (by default default_chunk); throws std::invalid_argument for ranks < 1,
// ranks > kMaxDealRanks or chunk < 1.
inline constexpr int kMaxDealRanks = 4096;
Deal deal_round_robin(std::int64_t tets, int ranks, std::int64_t chunk = 0);
// One compact block of consecutive tetrahedra per rank (what a graph partitioner's compact
// parts amount to in a spatial order). Same errors.
Deal deal_blocks(std::int64_t tets, int ranks);

// Per rank, the tetrahedra that the hyperplane cuts (vertices on both sides, s >= 0 counting as
// above, as the slice counts them). Precondition: the arrays passed check_device_structure.
std::vector<std::int64_t> cut_per_rank(const DeviceArrays& d, const Deal& deal, const Hyperplane& h);

// Per offset and rank, the tetrahedra that the hyperplanes n.x = offsets[k] (n normalized, as
// Hyperplane::make does) cut, counted by each
// tetrahedron's range of n.x over its vertices (min < d <= max: a sweep's counts in one pass
// over the tetrahedra, where cut_per_rank would take one per offset). Offsets ascending.
std::vector<std::vector<std::int64_t>> cut_per_rank_sweep(const DeviceArrays& d, const Deal& deal,
                                                         const glm::dvec4& normal, const std::vector<double>& offsets);

// Per rank, its ghost layer: the tetrahedra of other ranks that share an edge with one of its
// own (every edge ring walked once). Throws std::invalid_argument beyond 64 ranks (a rank's
// neighbours are a 64-bit mask). Precondition: as above.
std::vector<std::int64_t> ghosts_per_rank(const DeviceArrays& d, const Deal& deal);
// The ghost layer of one rank, for any number of ranks: the ring round every edge of each of its
// own tetrahedra walked (a ring once per own tetrahedron on it). Precondition: as above.
std::int64_t ghosts_of_rank(const DeviceArrays& d, const Deal& deal, int rank);

// The largest count over the mean (1 for a perfect balance; 0 for no work at all).
double imbalance(const std::vector<std::int64_t>& per_rank);

}  // namespace hs
