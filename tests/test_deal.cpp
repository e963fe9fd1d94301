// The tetrahedra dealt out to ranks (cluster/deal.h): every tetrahedron to one rank; a moving
// hyperplane's work balanced by the round robin where compact blocks are not; the ghost layer
// against a brute-force count over edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "cluster/deal.h"
#include "complex/device_form.h"
#include "engine/engine.h"
#include "test_support.h"

namespace hs {
namespace {

TEST(Deal, EveryTetrahedronGoesToOneRank) {
  for (const std::int64_t T : {1, 7, 4096, 10000, 41809})
    for (const int ranks : {1, 2, 3, 8, 64})
      for (const std::int64_t chunk : {1, 5, 4096})
        for (const Deal& deal : {deal_round_robin(T, ranks, chunk), deal_blocks(T, ranks)}) {
          std::vector<int> owner(static_cast<std::size_t>(T), -1);
          std::int64_t total = 0;
          for (int r = 0; r < ranks; ++r) {
            for (const auto& [lo, hi] : deal.ranges(r))
              for (std::int64_t t = lo; t < hi; ++t) {
                ASSERT_EQ(owner[t], -1) << "tetrahedron " << t << " dealt twice";
                owner[t] = r;
                ASSERT_EQ(deal.rank_of(t), r);
              }
            total += deal.tets_of(r);
          }
          EXPECT_EQ(total, T);
          EXPECT_EQ(std::count(owner.begin(), owner.end(), -1), 0);
        }
  EXPECT_THROW(deal_round_robin(10, 0), std::invalid_argument);
  EXPECT_THROW(deal_round_robin(10, kMaxDealRanks + 1), std::invalid_argument);
  EXPECT_THROW(deal_round_robin(10, 2, -1), std::invalid_argument);
  // The default chunk: 4096 on a large complex, smaller where a rank would get under 16 chunks.
  EXPECT_EQ(deal_round_robin(5300000, 4).chunk, kDealChunk);
  EXPECT_EQ(deal_round_robin(5300000, 4096).chunk, 5300000 / (16 * 4096));
  EXPECT_EQ(deal_round_robin(13000, 3).chunk, 13000 / 48);
  EXPECT_EQ(deal_round_robin(100, 3).chunk, 64);
}

// The cut tetrahedra per rank sum to the engine's active set on every plate offset, and the
// round robin in small chunks keeps every rank near the mean where a section cuts a thousand
// tetrahedra or more (at this size 62 chunks or more of 16 for 4 ranks; measured 1.03-1.16).
// Which deal wins at scale is the bench's to say (bench/bench_deal.cpp).
TEST(Deal, TheCutTetrahedraPerRankAreTheSlicesActiveSet) {
  const TetComplex& c = test::torus3(6500);
  const std::vector<std::uint32_t> glue = pack_gluings(c);
  const DeviceArrays d = device_arrays(c, glue);
  EngineOptions o;
  o.backend = Backend::Serial;
  const std::unique_ptr<Engine> engine = make_engine(c, o);
  int large = 0;
  for (int k = 0; k < 8; ++k) {
    const Hyperplane h = Hyperplane::make(glm::dvec4(0, 0, 0, 1), 0.1 + 6.5 * k / 7.0);
    Surface s;
    engine->slice(h, s);
    for (const Deal& deal : {deal_round_robin(c.num_tets(), 4, 16), deal_round_robin(c.num_tets(), 3),
                             deal_blocks(c.num_tets(), 5)}) {
      const std::vector<std::int64_t> cut = cut_per_rank(d, deal, h);
      std::int64_t sum = 0;
      for (const std::int64_t n : cut) sum += n;
      EXPECT_EQ(sum, static_cast<std::int64_t>(s.active_tets.size())) << "offset " << h.offset;
    }
    if (s.active_tets.size() >= 1000) {
      ++large;
      EXPECT_LT(imbalance(cut_per_rank(d, deal_round_robin(c.num_tets(), 4, 16), h)), 1.3) << "offset " << h.offset;
    }
  }
  EXPECT_GE(large, 5);
  EXPECT_EQ(imbalance({0, 0}), 0.0);
  EXPECT_EQ(imbalance({2, 2, 2}), 1.0);
  EXPECT_DOUBLE_EQ(imbalance({1, 3}), 1.5);
}

// Ghosts against a brute-force count: tetrahedra of other ranks that hold one of the rank's
// edges (an edge is its two vertex ids in a simplicial complex).
TEST(Deal, TheGhostLayerIsEveryOtherRanksTetrahedronOnAnEdgeOfTheRank) {
  for (const TetComplex* c : {&test::torus3(1000), &test::graph3(600)}) {
    const std::vector<std::uint32_t> glue = pack_gluings(*c);
    const DeviceArrays d = device_arrays(*c, glue);
    for (const Deal& deal : {deal_round_robin(c->num_tets(), 3, 64), deal_blocks(c->num_tets(), 4)}) {
      std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::int64_t>> around;
      for (std::int64_t t = 0; t < c->num_tets(); ++t)
        for (int i = 0; i < 4; ++i)
          for (int j = i + 1; j < 4; ++j)
            around[{std::min(c->vertex(t, i), c->vertex(t, j)), std::max(c->vertex(t, i), c->vertex(t, j))}].push_back(t);
      std::vector<std::set<std::int64_t>> ghosts(static_cast<std::size_t>(deal.ranks));
      for (const auto& [edge, tets] : around)
        for (const std::int64_t t : tets)
          for (const std::int64_t u : tets)
            if (deal.rank_of(u) != deal.rank_of(t)) ghosts[deal.rank_of(t)].insert(u);
      const std::vector<std::int64_t> got = ghosts_per_rank(d, deal);
      for (int r = 0; r < deal.ranks; ++r) EXPECT_EQ(got[r], static_cast<std::int64_t>(ghosts[r].size())) << "rank " << r;
    }
    EXPECT_EQ(ghosts_per_rank(d, deal_blocks(c->num_tets(), 1)), std::vector<std::int64_t>{0});
    // One rank at a time, for any number of ranks: the same counts.
    for (const Deal& deal : {deal_round_robin(c->num_tets(), 5, 32), deal_blocks(c->num_tets(), 7)}) {
      const std::vector<std::int64_t> all = ghosts_per_rank(d, deal);
      for (int r = 0; r < deal.ranks; ++r) EXPECT_EQ(ghosts_of_rank(d, deal, r), all[r]) << "rank " << r;
    }
    EXPECT_THROW(ghosts_per_rank(d, deal_round_robin(c->num_tets(), 65, 1)), std::invalid_argument);
  }
}

// A sweep's cut counts in one pass: per offset, what cut_per_rank counts one offset at a time
// (offsets away from the vertices' heights, where the two roundings could differ).
TEST(Deal, ASweepsCutsPerRankAreEachOffsetsCuts) {
  const TetComplex& c = test::torus3(2000);
  const std::vector<std::uint32_t> glue = pack_gluings(c);
  const DeviceArrays d = device_arrays(c, glue);
  std::vector<double> offsets;
  for (int k = 0; k < 25; ++k) offsets.push_back(-6.9 + 13.8 * k / 24.0 + 1e-4 * k);
  for (const glm::dvec4 n : {glm::dvec4(0, 0, 0, 1), glm::dvec4(1, 1, 0, 1)}) {
    const Deal deal = deal_round_robin(c.num_tets(), 6, 50);
    const auto sweep = cut_per_rank_sweep(d, deal, n, offsets);
    ASSERT_EQ(sweep.size(), offsets.size());
    std::int64_t total = 0;
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      EXPECT_EQ(sweep[k], cut_per_rank(d, deal, Hyperplane::make(n, offsets[k]))) << "offset " << k;
      for (const std::int64_t x : sweep[k]) total += x;
    }
    EXPECT_GT(total, 1000);
  }
}

}  // namespace
}  // namespace hs
