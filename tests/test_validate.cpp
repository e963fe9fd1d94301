// validate() catches each invariant broken on purpose and names the tetrahedron and facet.
#include <gtest/gtest.h>

#include <string>

#include "test_support.h"
#include "complex/gluing.h"
#include "complex/validate.h"

namespace hs {
namespace {

TetComplex fresh() { return test::torus3(600); }

void expect_error(const TetComplex& c, const std::string& fragment, std::int64_t tet = -2) {
  const Validation v = validate(c);
  ASSERT_FALSE(v.ok) << "expected an error containing '" << fragment << "'";
  EXPECT_NE(v.error.find(fragment), std::string::npos) << v.error;
  if (tet != -2) {
    EXPECT_EQ(v.tet, tet) << v.error;
  }
}

TEST(Validate, TheIntactComplexPasses) {
  const Validation v = validate(fresh());
  EXPECT_TRUE(v.ok) << v.error;
}

TEST(Validate, InconsistentArraySizes) {
  TetComplex c = fresh();
  c.adj.pop_back();
  expect_error(c, "inconsistent sizes");
}

TEST(Validate, VertexIdOutOfRange) {
  TetComplex c = fresh();
  c.tet_vertices[4 * 5 + 2] = static_cast<std::int32_t>(c.num_vertices());
  expect_error(c, "vertex id", 5);
  EXPECT_EQ(validate(c).facet, 2);
}

TEST(Validate, NeighbourOutOfRange) {
  TetComplex c = fresh();
  c.adj[4 * 9 + 1] = -7;
  expect_error(c, "neighbour id -7 out of range", 9);
}

TEST(Validate, GluingThatIsNotAPermutation) {
  TetComplex c = fresh();
  c.pmt[4 * 3 + 0] = Perm::from_code(0x00);  // 0000
  expect_error(c, "is not a permutation", 3);
}

TEST(Validate, RepeatedVertex) {
  TetComplex c = fresh();
  c.tet_vertices[4 * 11 + 3] = c.tet_vertices[4 * 11 + 0];
  expect_error(c, "repeats vertex", 11);
}

TEST(Validate, AdjacencyNotReciprocal) {
  TetComplex c = fresh();
  const std::int32_t u = c.adj[4 * 20 + 1];
  c.adj[4 * 20 + 1] = u == 0 ? 1 : 0;
  const Validation v = validate(c);
  ASSERT_FALSE(v.ok);
  EXPECT_NE(v.error.find("not reciprocal"), std::string::npos) << v.error;
  EXPECT_TRUE(v.tet == 20 || v.tet == u || v.tet == (u == 0 ? 1 : 0)) << v.error;
}

TEST(Validate, GluingsNotInverse) {
  TetComplex c = fresh();
  const Perm s = c.pmt[4 * 30 + 0];
  // Swap two labels of the shared facet: s[0] (the far vertex) is kept.
  c.pmt[4 * 30 + 0] = s * Perm::transposition(1, 2);
  const Validation v = validate(c);
  ASSERT_FALSE(v.ok);
  EXPECT_NE(v.error.find("are not inverse"), std::string::npos) << v.error;
  EXPECT_TRUE(v.tet == 30 || v.tet == c.adj[4 * 30 + 0]) << v.error;
}

TEST(Validate, FacetVerticesDoNotMatch) {
  TetComplex c = fresh();
  // Move label 0 of tetrahedron 40 to a vertex it does not have.
  std::int32_t other = 0;
  auto has = [&](std::int32_t v) {
    for (int i = 0; i < 4; ++i)
      if (c.vertex(40, i) == v) return true;
    return false;
  };
  while (has(other)) ++other;
  c.tet_vertices[4 * 40 + 0] = other;
  expect_error(c, "meets label");
}

TEST(Validate, VertexLinkNotASphere) {
  // Pinch two vertices three edges apart (so that no edge or facet doubles): the one vertex
  // then has a link of two spheres.
  TetComplex c = fresh();
  const std::int32_t v = c.vertex(0, 0);
  std::vector<char> near(c.num_vertices(), 0);
  near[v] = 1;
  for (int ring = 0; ring < 2; ++ring) {
    std::vector<char> next = near;
    for (std::int64_t t = 0; t < c.num_tets(); ++t) {
      bool touches = false;
      for (int i = 0; i < 4; ++i) touches |= near[c.vertex(t, i)] != 0;
      if (touches)
        for (int i = 0; i < 4; ++i) next[c.vertex(t, i)] = 1;
    }
    near = next;
  }
  std::int32_t w = 0;
  while (near[w]) ++w;
  for (auto& x : c.tet_vertices)
    if (x == w) x = v;
  expect_error(c, "link of vertex " + std::to_string(v) + " is not connected");
}

TEST(Validate, NonSimplicialComplexesAreRefused) {
  // Pinch two vertices two edges apart: edges to their common neighbours double.
  TetComplex c = fresh();
  const std::int32_t v = c.vertex(0, 0);
  std::vector<char> star(c.num_vertices(), 0), second(c.num_vertices(), 0);
  star[v] = 1;
  for (std::int64_t t = 0; t < c.num_tets(); ++t) {
    bool touches = false;
    for (int i = 0; i < 4; ++i) touches |= c.vertex(t, i) == v;
    if (touches)
      for (int i = 0; i < 4; ++i) star[c.vertex(t, i)] = 1;
  }
  for (std::int64_t t = 0; t < c.num_tets(); ++t) {
    bool touches = false;
    for (int i = 0; i < 4; ++i) touches |= star[c.vertex(t, i)] && c.vertex(t, i) != v;
    if (touches)
      for (int i = 0; i < 4; ++i) second[c.vertex(t, i)] = 1;
  }
  std::int32_t w = 0;
  while (star[w] || !second[w]) ++w;
  for (auto& x : c.tet_vertices)
    if (x == w) x = v;
  expect_error(c, "the engine slices simplicial complexes");
}

TEST(Validate, ACutOpenFacetIsRefusedAsNotSimplicial) {
  // Cutting one facet of the 3-torus open leaves a cavity bounded by the facet's two sides:
  // the 3-torus less a ball, but its boundary is two triangles on the same three vertices, and
  // a section through it would weld its slit shut. Refused, naming the facet's vertices.
  TetComplex c = fresh();
  const std::int32_t u = c.adj[0];
  const int back = c.pmt[0][0];
  c.adj[0] = -1;
  c.adj[4 * u + back] = -1;
  c.pmt[0] = Perm();
  c.pmt[4 * u + back] = Perm();
  const Validation v = validate(c);
  ASSERT_FALSE(v.ok);
  EXPECT_NE(v.error.find("two different facets have vertices"), std::string::npos) << v.error;
}

TEST(Validate, InconsistentOrientation) {
  TetComplex c = fresh();
  test::relabel(c, 17, Perm::transposition(2, 3));
  const Validation v = validate(c);
  ASSERT_FALSE(v.ok);
  EXPECT_NE(v.error.find("orientation is not consistent"), std::string::npos) << v.error;
  EXPECT_TRUE(v.topology.orientable);
  EXPECT_FALSE(v.topology.oriented);
  // An even relabelling keeps every invariant.
  TetComplex d = fresh();
  test::relabel(d, 17, Perm(1, 2, 0, 3));
  EXPECT_TRUE(validate(d).ok) << validate(d).error;
}

TEST(Validate, TheOrientingSearchFlipsTheDoubleOfASimplex) {
  TetComplex c;
  c.position.assign(4, glm::vec4(0.0f));
  c.tet_vertices = {0, 1, 2, 3, 0, 1, 2, 3};
  c.adj = {1, 1, 1, 1, 0, 0, 0, 0};
  c.pmt.assign(8, Perm());  // identity gluings between two tetrahedra: the double of a simplex
  Validation v = validate(c);
  EXPECT_TRUE(v.topology.manifold) << v.error;
  EXPECT_FALSE(v.ok);  // identity gluings are even: not oriented as stored
  EXPECT_TRUE(v.topology.orientable);
  orient_by_search(c);  // flips the second tetrahedron
  v = validate(c);
  EXPECT_TRUE(v.ok) << v.error;
  EXPECT_EQ(v.topology.euler, 0);
}

TEST(Validate, TheOrientingSearchRefusesConflictingParities) {
  // Two tetrahedra glued along all four facets, three gluings even and one odd: around the
  // loop t0 -> t1 -> t0 the orientation would have to flip.
  TetComplex c;
  c.position.assign(4, glm::vec4(0.0f));
  c.tet_vertices = {0, 1, 2, 3, 0, 1, 2, 3};
  c.adj = {1, 1, 1, 1, 0, 0, 0, 0};
  c.pmt.assign(8, Perm());
  c.pmt[2] = c.pmt[4 + 2] = Perm::transposition(0, 1);
  try {
    orient_by_search(c);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not orientable"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hs
