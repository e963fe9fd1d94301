// validate() catches each invariant broken on purpose and names the tetrahedron and facet; its
// linear passes agree with the reference validator on every complex, thread count and damage.
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <map>
#include <random>
#include <tuple>
#include <string>

#include <glm/vec3.hpp>

#include "test_support.h"
#include "complex/device_form.h"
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

// The same verdict, the same first failure and, on success, every field of the topology.
void expect_same(const Validation& got, const Validation& want, const std::string& what) {
  ASSERT_EQ(got.ok, want.ok) << what << ": got '" << got.error << "', the reference '" << want.error << "'";
  EXPECT_EQ(got.error, want.error) << what;
  EXPECT_EQ(got.tet, want.tet) << what;
  EXPECT_EQ(got.facet, want.facet) << what;
  if (!want.ok) return;
  const Topology &a = got.topology, &b = want.topology;
  EXPECT_EQ(a.vertices, b.vertices) << what;
  EXPECT_EQ(a.edges, b.edges) << what;
  EXPECT_EQ(a.facets, b.facets) << what;
  EXPECT_EQ(a.tets, b.tets) << what;
  EXPECT_EQ(a.boundary_facets, b.boundary_facets) << what;
  EXPECT_EQ(a.euler, b.euler) << what;
  EXPECT_EQ(a.boundary_vertices, b.boundary_vertices) << what;
  EXPECT_EQ(a.boundary_euler, b.boundary_euler) << what;
  EXPECT_EQ(a.closed, b.closed) << what;
  EXPECT_EQ(a.orientable, b.orientable) << what;
  EXPECT_EQ(a.orientation_loop, b.orientation_loop) << what;
  EXPECT_EQ(a.oriented, b.oriented) << what;
  EXPECT_EQ(a.manifold, b.manifold) << what;
  EXPECT_EQ(a.min_edge_degree, b.min_edge_degree) << what;
  EXPECT_EQ(a.max_edge_degree, b.max_edge_degree) << what;
  EXPECT_EQ(a.mean_edge_degree, b.mean_edge_degree) << what;
  EXPECT_EQ(a.edge_degree_sum, b.edge_degree_sum) << what;
  EXPECT_EQ(a.zero_normals, b.zero_normals) << what;
}

// validate() (the passes, on every hardware thread) and the passes on the device form with 1 to
// 7 threads (small complexes shared out finely, so most rings cross a range and phase 2 of the
// ring pass walks them) against the reference.
void expect_passes_agree(const TetComplex& c, const std::string& what) {
  const Validation want = validate_reference(c);
  expect_same(validate(c), want, what + ", validate()");
  if (c.num_tets() == 0 || c.adj.size() != c.tet_vertices.size()) return;
  bool packable = true;
  for (std::size_t k = 0; k < c.adj.size(); ++k)
    packable &= c.adj[k] >= -1 && c.adj[k] < c.num_tets() && Perm::is_valid_code(c.pmt[k].code());
  if (!packable) return;
  const std::vector<std::uint32_t> glue = pack_gluings(c);
  for (const unsigned threads : {1u, 2u, 3u, 7u}) {
    const DeviceArrays d = device_arrays(c, glue);
    const Validation guard = check_device_structure(d, threads);
    const Validation got = validate(d, threads);
    // Where the guard refuses, the reference names the failure if the arrays still make a
    // complex (every vertex id in range), else the guard's own words do.
    if (!guard.ok) {
      bool in_range = true;
      for (const std::int32_t x : c.tet_vertices) in_range &= x >= 0 && x < c.num_vertices();
      EXPECT_FALSE(want.ok) << what;
      EXPECT_EQ(got.error, in_range ? want.error : guard.error) << what;
      continue;
    }
    expect_same(got, want, what + ", " + std::to_string(threads) + " threads");
  }
}

// The periodic Kuhn triangulation of the flat 3-torus of n[0] x n[1] x n[2] unit cubes (each
// cube cut into six tetrahedra round its diagonal), glued by the lattice, not by vertex ids: with
// a side of 2 cubes the two edges from a vertex to its neighbours on either side along that axis
// join the same two vertices, while every vertex link is still a sphere.
TetComplex kuhn_torus(const int n[3]) {
  TetComplex c;
  auto id = [&](int x, int y, int z) {
    return static_cast<std::int32_t>(((x % n[0] + n[0]) % n[0]) + n[0] * (((y % n[1] + n[1]) % n[1]) + n[1] * ((z % n[2] + n[2]) % n[2])));
  };
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) c.position.push_back(glm::vec4(x, y, z, 0));
  c.normal4.assign(c.position.size(), glm::vec4(0, 0, 0, 1));
  std::vector<glm::ivec3> corner;  // the unwrapped lattice point of each tetrahedron label
  const int axes[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x)
        for (const auto& a : axes) {
          glm::ivec3 p[4] = {{x, y, z}, {x, y, z}, {x, y, z}, {x + 1, y + 1, z + 1}};
          p[1][a[0]] += 1;
          p[2] = p[1];
          p[2][a[1]] += 1;
          const glm::ivec3 e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
          const int det = e1.x * (e2.y * e3.z - e2.z * e3.y) - e1.y * (e2.x * e3.z - e2.z * e3.x) +
                          e1.z * (e2.x * e3.y - e2.y * e3.x);
          if (det < 0) std::swap(p[2], p[3]);
          for (const glm::ivec3& q : p) {
            corner.push_back(q);
            c.tet_vertices.push_back(id(q.x, q.y, q.z));
          }
        }
  // Facets matched by their lattice points translated to put the smallest in the first cell.
  const std::int64_t T = c.num_tets();
  std::map<std::array<int, 9>, std::pair<std::int64_t, int>> open;
  c.adj.assign(4 * T, -1);
  c.pmt.assign(4 * T, Perm());
  auto key_of = [&](std::int64_t t, int i, glm::ivec3& shift) {
    std::array<glm::ivec3, 3> q;
    int k = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i) q[k++] = corner[4 * t + j];
    std::sort(q.begin(), q.end(), [](const glm::ivec3& a, const glm::ivec3& b) {
      return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    });
    shift = glm::ivec3(((q[0].x % n[0]) + n[0]) % n[0], ((q[0].y % n[1]) + n[1]) % n[1], ((q[0].z % n[2]) + n[2]) % n[2]) - q[0];
    std::array<int, 9> key{};
    for (int m = 0; m < 3; ++m)
      for (int d = 0; d < 3; ++d) key[3 * m + d] = q[m][d] + shift[d];
    return key;
  };
  for (std::int64_t t = 0; t < T; ++t)
    for (int i = 0; i < 4; ++i) {
      glm::ivec3 shift;
      const auto key = key_of(t, i, shift);
      const auto it = open.find(key);
      if (it == open.end()) {
        open.emplace(key, std::make_pair(t, i));
        continue;
      }
      const auto [u, iu] = it->second;
      glm::ivec3 su;
      key_of(u, iu, su);
      int image[4] = {0, 0, 0, 0};  // label of t -> label of u
      image[i] = iu;
      for (int j = 0; j < 4; ++j)
        if (j != i)
          for (int l = 0; l < 4; ++l)
            if (l != iu && corner[4 * t + j] + shift == corner[4 * u + l] + su) image[j] = l;
      const Perm s(image[0], image[1], image[2], image[3]);
      c.adj[4 * t + i] = static_cast<std::int32_t>(u);
      c.pmt[4 * t + i] = s;
      c.adj[4 * u + iu] = static_cast<std::int32_t>(t);
      c.pmt[4 * u + iu] = s.inverse();
      open.erase(it);
    }
  return c;
}

TEST(ValidatePasses, TwoEdgesOnTheSameTwoVerticesAreRefusedThoughEveryLinkIsASphere) {
  const int fine[3] = {3, 3, 4}, thin[3] = {2, 3, 3};
  const TetComplex good = kuhn_torus(fine);
  const Validation v = validate(good);
  ASSERT_TRUE(v.ok) << v.error;
  EXPECT_EQ(v.topology.euler, 0);
  EXPECT_EQ(v.topology.edges, 7 * 36);  // seven edges per vertex of the Kuhn lattice
  expect_passes_agree(good, "3 x 3 x 4");
  const TetComplex doubled = kuhn_torus(thin);
  const Validation w = validate_reference(doubled);
  ASSERT_FALSE(w.ok);
  EXPECT_NE(w.error.find("two different edges join vertices"), std::string::npos) << w.error;
  expect_passes_agree(doubled, "2 x 3 x 3");
}

// c with each component of its boundary coned off to a new vertex: the apex's link is that
// component (a torus for the thickened torus), connected and not a sphere.
TetComplex cone_boundary(TetComplex c) {
  const std::int64_t T = c.num_tets();
  std::vector<std::pair<std::int64_t, int>> facets;  // the boundary facets (t, i)
  for (std::int64_t t = 0; t < T; ++t)
    for (int i = 0; i < 4; ++i)
      if (c.adj[4 * t + i] < 0) facets.emplace_back(t, i);
  // The boundary's components: facets joined across their edges.
  std::vector<std::size_t> parent(facets.size());
  for (std::size_t f = 0; f < parent.size(); ++f) parent[f] = f;
  const std::function<std::size_t(std::size_t)> root = [&](std::size_t f) {
    return parent[f] == f ? f : parent[f] = root(parent[f]);
  };
  auto edge = [](std::int32_t a, std::int32_t b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  std::map<std::pair<std::int32_t, std::int32_t>, std::size_t> by_edge;
  std::vector<std::array<std::int32_t, 3>> labels(facets.size());  // the labels of t on facet i
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto [t, i] = facets[f];
    int k = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i) labels[f][k++] = j;
    for (int m = 0; m < 3; ++m) {
      const auto key = edge(c.vertex(t, labels[f][m]), c.vertex(t, labels[f][(m + 1) % 3]));
      const auto [it, fresh] = by_edge.emplace(key, f);
      if (!fresh) parent[root(f)] = root(it->second);
    }
  }
  std::map<std::size_t, std::int32_t> apex;
  for (std::size_t f = 0; f < facets.size(); ++f)
    if (apex.emplace(root(f), static_cast<std::int32_t>(c.position.size())).second) {
      c.position.push_back(glm::vec4(0.0f));
      c.normal4.push_back(glm::vec4(0, 0, 0, 1));
      if (!c.param.empty()) c.param.push_back(glm::vec3(0.0f));
    }
  // New tetrahedron T + f: labels 0-2 on facet f's vertices, 3 the apex; oriented so that its
  // gluing to t is odd.
  for (std::size_t f = 0; f < facets.size(); ++f) {
    const auto [t, i] = facets[f];
    std::array<std::int32_t, 3>& l = labels[f];
    if (Perm(l[0], l[1], l[2], i).sign() > 0) std::swap(l[0], l[1]);
    const std::int64_t n = T + static_cast<std::int64_t>(f);
    for (int m = 0; m < 3; ++m) c.tet_vertices.push_back(c.vertex(t, l[m]));
    c.tet_vertices.push_back(apex[root(f)]);
    const Perm s(l[0], l[1], l[2], i);  // labels of the new tetrahedron -> labels of t
    for (int m = 0; m < 4; ++m) c.adj.push_back(-1), c.pmt.push_back(Perm());
    c.adj[4 * n + 3] = static_cast<std::int32_t>(t);
    c.pmt[4 * n + 3] = s;
    c.adj[4 * t + i] = static_cast<std::int32_t>(n);
    c.pmt[4 * t + i] = s.inverse();
  }
  // The new tetrahedra glued to each other across (edge, apex).
  std::map<std::pair<std::int32_t, std::int32_t>, std::pair<std::int64_t, int>> open;
  for (std::int64_t n = T; n < c.num_tets(); ++n)
    for (int m = 0; m < 3; ++m) {
      const auto key = edge(c.vertex(n, (m + 1) % 3), c.vertex(n, (m + 2) % 3));
      const auto it = open.find(key);
      if (it == open.end()) {
        open.emplace(key, std::make_pair(n, m));
        continue;
      }
      const auto [u, mu] = it->second;
      int image[4];
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k)
          if (c.vertex(u, k) == c.vertex(n, j)) image[j] = k;
      image[m] = mu;
      const Perm s(image[0], image[1], image[2], image[3]);
      c.adj[4 * n + m] = static_cast<std::int32_t>(u);
      c.pmt[4 * n + m] = s;
      c.adj[4 * u + mu] = static_cast<std::int32_t>(n);
      c.pmt[4 * u + mu] = s.inverse();
      open.erase(it);
    }
  c.owner_mask.clear();
  return c;
}

TEST(ValidatePasses, AConnectedLinkThatIsNotASphereIsRefused) {
  const TetComplex coned = cone_boundary(test::described("thick_torus.toml", 600));
  const Validation w = validate_reference(coned);
  ASSERT_FALSE(w.ok);
  EXPECT_NE(w.error.find("has Euler characteristic 0, not that of a sphere"), std::string::npos) << w.error;
  expect_passes_agree(coned, "the thickened torus coned off");
  // Two pinches more (each a vertex whose link is two spheres) balance the two cones in the
  // Euler characteristic, so that only the links' connectedness tells.
  TetComplex pinched = coned;
  for (int k = 0; k < 2; ++k) {
    const std::int32_t v = pinched.vertex(40 * k, 0);
    std::vector<char> near(pinched.num_vertices(), 0);
    near[v] = 1;
    for (int ring = 0; ring < 2; ++ring) {
      std::vector<char> next = near;
      for (std::int64_t t = 0; t < pinched.num_tets(); ++t) {
        bool touches = false;
        for (int i = 0; i < 4; ++i) touches |= near[pinched.vertex(t, i)] != 0;
        if (touches)
          for (int i = 0; i < 4; ++i) next[pinched.vertex(t, i)] = 1;
      }
      near = next;
    }
    std::int32_t far = pinched.num_vertices() - 3;  // clear of the apexes
    while (near[far]) --far;
    for (auto& x : pinched.tet_vertices)
      if (x == far) x = v;
  }
  const Validation p = validate_reference(pinched);
  ASSERT_FALSE(p.ok);
  EXPECT_NE(p.error.find("is not connected"), std::string::npos) << p.error;
  expect_passes_agree(pinched, "coned and pinched twice");
  // The ball coned off is the 3-sphere: every link a sphere.
  const TetComplex sphere = cone_boundary(test::graph3(600));
  const Validation v = validate(sphere);
  ASSERT_TRUE(v.ok) << v.error;
  EXPECT_TRUE(v.topology.closed);
  expect_passes_agree(sphere, "the ball coned off");
}

TEST(ValidatePasses, AgreeWithTheReferenceOnEveryComplexOfTheZoo) {
  for (const test::ZooCase& z : test::zoo()) {
    TetComplex c = z.get();
    expect_passes_agree(c, z.name);
    c.owner_mask = edge_owner_masks(c.num_tets(), pack_gluings(c).data());
    expect_passes_agree(c, z.name + " with owner masks");
  }
}

TEST(ValidatePasses, OwnerMasksAreTheSameOnEveryThreadCount) {
  for (const test::ZooCase& z : test::zoo()) {
    const TetComplex& c = z.get();
    const std::vector<std::uint32_t> glue = pack_gluings(c);
    const std::vector<std::uint8_t> one = edge_owner_masks(c.num_tets(), glue.data(), 1);
    for (const unsigned threads : {2u, 3u, 5u, 16u})
      EXPECT_EQ(edge_owner_masks(c.num_tets(), glue.data(), threads), one) << z.name << ", " << threads << " threads";
  }
}

// Damage of every kind the passes check, drawn at random (seeded: HS_TEST_SEED), on a closed
// orientable, a non-orientable and a bounded complex: each damaged complex gets the reference's
// verdict and first failure, and an intact one (a renaming of vertices) its topology.
TEST(ValidatePasses, AgreeWithTheReferenceOnRandomDamage) {
  std::mt19937_64 rng(test::seed());
  const TetComplex* bases[] = {&test::torus3(600), &test::klein3(600), &test::graph3(600),
                               &test::described("thick_torus.toml", 600)};
  int refused = 0, kept = 0;
  for (int trial = 0; trial < 96; ++trial) {
    TetComplex c = *bases[trial % 4];
    const std::int64_t T = c.num_tets(), V = c.num_vertices();
    std::uniform_int_distribution<std::int64_t> tet(0, T - 1), vertex(0, V - 1);
    const int kind = static_cast<int>((trial / 4) % 7);
    std::string what = "trial " + std::to_string(trial) + " kind " + std::to_string(kind);
    switch (kind) {
      case 0: {  // pinch two vertices into one: a repeated vertex, doubled edges or facets, a link in pieces
        const std::int32_t v = static_cast<std::int32_t>(vertex(rng)), w = static_cast<std::int32_t>(vertex(rng));
        for (auto& x : c.tet_vertices)
          if (x == w) x = v;
        break;
      }
      case 1: {  // cut an interior facet open
        std::int64_t t = tet(rng);
        int i = 0;
        while (c.adj[4 * t + i] < 0 && i < 3) ++i;
        const std::int32_t u = c.adj[4 * t + i];
        if (u < 0) break;
        const int back = c.pmt[4 * t + i][i];
        c.adj[4 * t + i] = c.adj[4 * u + back] = -1;
        c.pmt[4 * t + i] = c.pmt[4 * u + back] = Perm();
        break;
      }
      case 2: {  // relabel a tetrahedron: an odd relabelling breaks the orientation as stored
        const Perm q = Perm::from_index(static_cast<unsigned>(rng() % 24));
        test::relabel(c, tet(rng), q);
        break;
      }
      case 3: {  // a wrong owner mask
        c.owner_mask = edge_owner_masks(T, pack_gluings(c).data());
        c.owner_mask[tet(rng)] ^= static_cast<std::uint8_t>(1u << (rng() % 6));
        break;
      }
      case 4:  // a vertex in no tetrahedron
        c.position.push_back(glm::vec4(0.0f));
        if (!c.normal4.empty()) c.normal4.push_back(glm::vec4(1, 0, 0, 0));
        if (!c.param.empty()) c.param.push_back(glm::vec3(0.0f));
        break;
      case 5: {  // two vertices swapped everywhere: the same complex, still valid
        const std::int32_t v = static_cast<std::int32_t>(vertex(rng)), w = static_cast<std::int32_t>(vertex(rng));
        for (auto& x : c.tet_vertices) x = x == v ? w : x == w ? v : x;
        std::swap(c.position[v], c.position[w]);
        break;
      }
      case 6: {  // one corner renamed to its tetrahedron's neighbour's vertex: facets that disagree
        const std::int64_t t = tet(rng);
        c.tet_vertices[4 * t + rng() % 4] = static_cast<std::int32_t>(vertex(rng));
        break;
      }
    }
    expect_passes_agree(c, what);
    (validate_reference(c).ok ? kept : refused) += 1;
  }
  // The draw met both verdicts (a test that only ever sees one proves little).
  EXPECT_GT(refused, 40);
  EXPECT_GT(kept, 10);
}

}  // namespace
}  // namespace hs
