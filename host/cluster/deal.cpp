#include "cluster/deal.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "common/slice.h"
#include "complex/ring_pass.h"

namespace hs {

namespace {

void check_ranks(int ranks, std::int64_t chunk) {
  if (ranks < 1 || ranks > 64) throw std::invalid_argument("ranks: " + std::to_string(ranks) + ", must be 1 to 64");
  if (chunk < 1) throw std::invalid_argument("chunk: " + std::to_string(chunk) + ", must be at least 1");
}

}  // namespace

std::vector<std::pair<std::int64_t, std::int64_t>> Deal::ranges(int rank) const {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for (std::int64_t first = std::int64_t(rank) * chunk; first < tets; first += std::int64_t(ranks) * chunk)
    out.emplace_back(first, std::min(tets, first + chunk));
  return out;
}

std::int64_t Deal::tets_of(int rank) const {
  std::int64_t n = 0;
  for (const auto& [lo, hi] : ranges(rank)) n += hi - lo;
  return n;
}

Deal deal_round_robin(std::int64_t tets, int ranks, std::int64_t chunk) {
  check_ranks(ranks, chunk);
  return Deal{tets, ranks, chunk};
}

Deal deal_blocks(std::int64_t tets, int ranks) {
  check_ranks(ranks, 1);
  return Deal{tets, ranks, std::max<std::int64_t>(1, (tets + ranks - 1) / ranks)};
}

std::vector<std::int64_t> cut_per_rank(const DeviceArrays& d, const Deal& deal, const Hyperplane& h) {
  std::vector<float> side(static_cast<std::size_t>(d.vertices));
  for (std::int64_t v = 0; v < d.vertices; ++v) side[v] = hs_vertex_side(d.position[v], h.normal, h.offset);
  std::vector<std::int64_t> cut(static_cast<std::size_t>(deal.ranks), 0);
  for (std::int64_t t = 0; t < d.tets; ++t) {
    int above = 0;
    for (int i = 0; i < 4; ++i) above += side[d.tet_vertices[4 * t + i]] >= 0.0f;
    if (above != 0 && above != 4) ++cut[deal.rank_of(t)];
  }
  return cut;
}

std::vector<std::int64_t> ghosts_per_rank(const DeviceArrays& d, const Deal& deal) {
  // Bit q of ghost_of[t]: some edge of t is also an edge of a tetrahedron of rank q. One thread:
  // a ring's visit writes the marks of all its tetrahedra (complex/ring_pass.h allows only the
  // owner's on several).
  std::vector<std::uint64_t> ranks_near(static_cast<std::size_t>(d.tets), 0);
  for_each_ring(d.tets, d.glue, 1, [&](unsigned, const Ring& ring) {
    std::uint64_t present = 0;
    for (std::size_t f = 0; f < ring.size; ++f) present |= std::uint64_t(1) << deal.rank_of(ring.flags[f].tet);
    for (std::size_t f = 0; f < ring.size; ++f) ranks_near[ring.flags[f].tet] |= present;
    return true;
  });
  std::vector<std::int64_t> ghosts(static_cast<std::size_t>(deal.ranks), 0);
  for (std::int64_t t = 0; t < d.tets; ++t) {
    const std::uint64_t others = ranks_near[t] & ~(std::uint64_t(1) << deal.rank_of(t));
    for (int q = 0; q < deal.ranks; ++q) ghosts[q] += (others >> q) & 1u;
  }
  return ghosts;
}

double imbalance(const std::vector<std::int64_t>& per_rank) {
  if (per_rank.empty()) return 0.0;
  const double total = double(std::accumulate(per_rank.begin(), per_rank.end(), std::int64_t(0)));
  if (total <= 0.0) return 0.0;
  return double(*std::max_element(per_rank.begin(), per_rank.end())) / (total / double(per_rank.size()));
}

}  // namespace hs
