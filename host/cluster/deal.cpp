#include "cluster/deal.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "common/slice.h"
#include "complex/ring_pass.h"

namespace hs {

namespace {

void check_ranks(int ranks, std::int64_t chunk) {
  if (ranks < 1 || ranks > kMaxDealRanks)
    throw std::invalid_argument("ranks: " + std::to_string(ranks) + ", must be 1 to " + std::to_string(kMaxDealRanks));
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
  if (chunk == 0) chunk = default_chunk(tets, ranks);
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

std::int64_t default_chunk(std::int64_t tets, int ranks) {
  return std::clamp<std::int64_t>(tets / (16 * std::int64_t(std::max(1, ranks))), 64, kDealChunk);
}

std::vector<std::vector<std::int64_t>> cut_per_rank_sweep(const DeviceArrays& d, const Deal& deal,
                                                         const glm::dvec4& normal, const std::vector<double>& offsets) {
  const std::size_t K = offsets.size();
  // A difference array per rank over the offsets: +1 at the first offset that cuts a
  // tetrahedron, -1 past the last.
  std::vector<std::vector<std::int64_t>> diff(static_cast<std::size_t>(deal.ranks), std::vector<std::int64_t>(K + 1, 0));
  std::vector<double> height(static_cast<std::size_t>(d.vertices));
  const glm::dvec4 n(Hyperplane::make(normal, 0.0).normal);  // the unit normal, as the slices have it
  for (std::int64_t v = 0; v < d.vertices; ++v) height[v] = glm::dot(n, glm::dvec4(d.position[v]));
  for (std::int64_t t = 0; t < d.tets; ++t) {
    double lo = height[d.tet_vertices[4 * t]], hi = lo;
    for (int i = 1; i < 4; ++i) {
      lo = std::min(lo, height[d.tet_vertices[4 * t + i]]);
      hi = std::max(hi, height[d.tet_vertices[4 * t + i]]);
    }
    // Cut by d when lo < d <= hi.
    const std::size_t first = static_cast<std::size_t>(std::upper_bound(offsets.begin(), offsets.end(), lo) - offsets.begin());
    const std::size_t past = static_cast<std::size_t>(std::upper_bound(offsets.begin(), offsets.end(), hi) - offsets.begin());
    if (first >= past) continue;
    std::vector<std::int64_t>& mine = diff[static_cast<std::size_t>(deal.rank_of(t))];
    ++mine[first];
    --mine[past];
  }
  std::vector<std::vector<std::int64_t>> cut(K, std::vector<std::int64_t>(static_cast<std::size_t>(deal.ranks), 0));
  for (int r = 0; r < deal.ranks; ++r) {
    std::int64_t running = 0;
    for (std::size_t k = 0; k < K; ++k) cut[k][r] = running += diff[r][k];
  }
  return cut;
}

std::int64_t ghosts_of_rank(const DeviceArrays& d, const Deal& deal, int rank) {
  std::vector<std::int32_t> met;
  for (const auto& [first, last] : deal.ranges(rank))
    for (std::int64_t t = first; t < last; ++t)
      for (hs_uint e = 0; e < 6u; ++e) {
        hs_ring_walk w = hs_ring_begin(static_cast<hs_int>(t), e);
        do
          if (deal.rank_of(w.tet) != rank) met.push_back(w.tet);
        while (hs_ring_step(&w, d.glue));
      }
  std::sort(met.begin(), met.end());
  return static_cast<std::int64_t>(std::unique(met.begin(), met.end()) - met.begin());
}

std::vector<std::int64_t> ghosts_per_rank(const DeviceArrays& d, const Deal& deal) {
  if (deal.ranks > 64) throw std::invalid_argument("ghosts_per_rank: at most 64 ranks (ghosts_of_rank takes any)");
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
