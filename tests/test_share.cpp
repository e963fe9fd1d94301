// A distributed slice in one process: each rank's share (its own tetrahedra and the ghost layer
// round their edges) sliced by its own engine, the pieces of its own tetrahedra merged, against
// the whole complex sliced at once: the same section, vertices, triangles and cut tetrahedra in
// the same order, bit for bit (cluster/share.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glm/common.hpp>

#include "cluster/share.h"
#include "complex/device_form.h"
#include "test_support.h"

namespace hs {
namespace {

void expect_same_surface(const Surface& got, const Surface& want, const std::string& what) {
  ASSERT_EQ(got.num_vertices(), want.num_vertices()) << what;
  ASSERT_EQ(got.num_triangles(), want.num_triangles()) << what;
  EXPECT_EQ(got.triangles, want.triangles) << what;
  EXPECT_EQ(got.triangle_tet, want.triangle_tet) << what;
  EXPECT_EQ(got.active_tets, want.active_tets) << what;
  EXPECT_EQ(got.rgba, want.rgba) << what;
  std::size_t differ = 0;
  for (std::size_t v = 0; v < want.num_vertices(); ++v)
    differ += got.position[v] != want.position[v] || got.normal[v] != want.normal[v];
  EXPECT_EQ(differ, 0u) << what << ": vertices whose position or normal differ in some bit";
}

TEST(Share, TheRanksPiecesMergeIntoTheWholeSectionBitForBit) {
  struct Case {
    const char* name;
    const TetComplex* complex;
  };
  const Case cases[] = {{"torus3 6500", &test::torus3(6500)},
                        {"klein3 2000 (non-orientable)", &test::klein3(2000)},
                        {"graph3 2000 (a ball)", &test::graph3(2000)},
                        {"sphere3 level 2 (averaged normals)", &test::sphere3(2)}};
  EngineOptions o;
  o.backend = Backend::Serial;
  int compared = 0;
  for (const Case& k : cases) {
    const TetComplex& c = *k.complex;
    const std::vector<std::uint32_t> glue = pack_gluings(c);
    const DeviceArrays d = device_arrays(c, glue);
    const std::unique_ptr<ComplexRows> rows = rows_of(d, c.exact_normals);
    const std::unique_ptr<Engine> whole = make_engine(c, o);
    // The bounding box's middle in each axis, and an oblique plane through it.
    glm::vec4 lo(1e30f), hi(-1e30f);
    for (const glm::vec4& x : c.position) lo = glm::min(lo, x), hi = glm::max(hi, x);
    const glm::vec4 mid = 0.5f * (lo + hi);
    const std::vector<Hyperplane> planes = {
        Hyperplane::make(glm::dvec4(0, 0, 0, 1), mid.w + 0.3 * (hi.w - mid.w)),
        Hyperplane::make(glm::dvec4(1, 0, 0, 0), mid.x),
        Hyperplane::make(glm::dvec4(1, 1, 0, 1), mid.x + mid.y + mid.w)};
    for (const Deal& deal : {deal_round_robin(c.num_tets(), 3, 64), deal_blocks(c.num_tets(), 2),
                             deal_round_robin(c.num_tets(), 5, 512), deal_blocks(c.num_tets(), 1)}) {
      std::vector<RankShare> shares;
      std::vector<std::unique_ptr<Engine>> engines;
      std::int64_t own = 0;
      for (int r = 0; r < deal.ranks; ++r) {
        shares.push_back(make_share(*rows, deal, r));
        // A rank the deal gave nothing (more ranks than chunks) has no engine and no piece.
        engines.push_back(shares.back().own > 0 ? make_share_engine(shares.back(), o) : nullptr);
        own += shares.back().own;
        if (deal.ranks > 1) {
          EXPECT_LT(shares.back().num_tets(), c.num_tets()) << k.name << ": a rank holds the whole";
        }
      }
      EXPECT_EQ(own, c.num_tets()) << k.name;
      for (const Hyperplane& h : planes) {
        Surface want;
        whole->slice(h, want);
        std::vector<SectionPiece> pieces;
        for (int r = 0; r < deal.ranks; ++r) {
          if (!engines[r]) continue;
          Surface s;
          engines[r]->slice(h, s);
          pieces.push_back(own_piece(shares[r], s));
        }
        expect_same_surface(merge_pieces(pieces), want,
                            std::string(k.name) + ", " + std::to_string(deal.ranks) + " ranks of chunks of " +
                                std::to_string(deal.chunk) + ", offset " + std::to_string(h.offset));
        compared += want.num_triangles() > 0;
      }
    }
  }
  EXPECT_GE(compared, 40);  // the planes cut every complex
}

}  // namespace
}  // namespace hs
