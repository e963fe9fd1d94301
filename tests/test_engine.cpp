// The engine: OpenCL path against the sequential path, geometry and topology oracles that do
// not use the kernels, routing against brute force, structured hyperplanes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include <glm/geometric.hpp>

#include "complex/normals.h"
#include "complex/validate.h"
#include "common/slice.h"
#include "engine/engine.h"
#include "engine/live_blocks.h"
#include "engine/resident.h"
#include "meshing/box_motions.h"
#include "meshing/rng.h"
#include "test_support.h"

namespace hs {
namespace {

// Tolerances of the parity tests. Positions are computed with the same float operations in
// the same order on both paths; normals use rsqrt (a few ulps on the device) and angles acos.
constexpr float kPositionTol = 1e-6f, kNormalTol = 1e-5f, kAngleTol = 1e-5f;

struct Pair {
  std::unique_ptr<Engine> serial, opencl;
};

Pair& engines(const TetComplex& c) {
  static std::map<const TetComplex*, Pair> cache;
  Pair& p = cache[&c];
  if (!p.serial) {
    p.serial = make_engine(c, {Backend::Serial});
    p.opencl = make_engine(c, {Backend::OpenCL});
  }
  return p;
}

Hyperplane random_plane(Rng& rng, const TetComplex& c) {
  glm::dvec4 n;
  do n = glm::dvec4(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  while (glm::length(n) < 0.2 || glm::length(n) > 1.0);
  n /= glm::length(n);
  double lo = 1e30, hi = -1e30;
  for (const auto& x : c.position) {
    const double s = glm::dot(glm::dvec4(x), n);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return Hyperplane::make(n, lo + (hi - lo) * rng.uniform(0.05, 0.95));
}

void expect_same(const Surface& a, const Surface& b) {
  ASSERT_EQ(a.active_tets, b.active_tets);
  ASSERT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.triangle_tet, b.triangle_tet);
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  for (std::size_t v = 0; v < a.num_vertices(); ++v) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_NEAR(a.position[v][k], b.position[v][k], kPositionTol) << "vertex " << v;
      ASSERT_NEAR(a.normal[v][k], b.normal[v][k], kNormalTol) << "vertex " << v;
      ASSERT_LE(std::abs(int((a.rgba[v] >> (8 * k)) & 255) - int((b.rgba[v] >> (8 * k)) & 255)), 1);
    }
    ASSERT_NEAR(a.normal[v].w, b.normal[v].w, kAngleTol) << "vertex " << v;
  }
}

using Case = test::ZooCase;
std::vector<Case> cases() { return test::zoo(); }

class EngineOn : public ::testing::TestWithParam<Case> {};

TEST_P(EngineOn, OpenClMatchesSequentialOnRandomHyperplanes) {
  const TetComplex& c = GetParam().get();
  Pair& e = engines(c);
  Rng rng(test::seed() + 100);
  Surface a, b;
  for (int k = 0; k < 12; ++k) {
    const Hyperplane h = random_plane(rng, c);
    e.serial->slice(h, a);
    e.opencl->slice(h, b);
    ASSERT_GT(a.num_triangles(), 0u);
    expect_same(a, b);
  }
}

// The OpenCL path writing the surface into the caller's vectors (zero copy, PoCL's CPU device)
// against the same kernels' device buffers read back: the same bits, over slices that grow,
// shrink and empty one reused Surface (each wrap must follow the vectors as they move).
TEST(Engine, ZeroCopyOutputMatchesReadBack) {
  const TetComplex& c = test::torus3(6500);
  EngineOptions copying{Backend::OpenCL};
  copying.zero_copy = false;
  const auto direct = make_engine(c, {Backend::OpenCL});
  const auto read_back = make_engine(c, copying);
  Surface a, b;
  const std::vector<double> offsets = {2.9, 6.2, -1.0, 40.0, 0.3, 5.5, 2.9};
  for (const double d : offsets) {
    const Hyperplane h = Hyperplane::make({0.1, -0.2, 0.3, 0.93}, d);
    direct->slice(h, a);
    read_back->slice(h, b);
    EXPECT_EQ(a.active_tets, b.active_tets) << d;
    EXPECT_EQ(a.triangles, b.triangles) << d;
    EXPECT_EQ(a.triangle_tet, b.triangle_tet) << d;
    EXPECT_EQ(a.position, b.position) << d;
    EXPECT_EQ(a.normal, b.normal) << d;
    EXPECT_EQ(a.rgba, b.rgba) << d;
    EXPECT_EQ(a.num_triangles() == 0, d == 40.0) << d;
  }
}

// The vertex owners a distributed rank keys by (EngineOptions::vertex_owners): each vertex's
// edge named by the lowest tetrahedron around it (the complexes of the zoo have one edge per
// pair of vertices) and its local edge, crossed by the hyperplane, in the order of the
// vertices; the same on both paths, zero copy or read back, and the section otherwise the one
// without them.
TEST_P(EngineOn, VertexOwnersNameEachVertexsEdgeOnBothPaths) {
  const TetComplex& c = GetParam().get();
  EngineOptions with{Backend::Serial};
  with.vertex_owners = true;
  const auto serial = make_engine(c, with);
  with.backend = Backend::OpenCL;
  const auto opencl = make_engine(c, with);
  with.zero_copy = false;
  const auto read_back = make_engine(c, with);
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> lowest;
  for (std::int32_t t = static_cast<std::int32_t>(c.num_tets()) - 1; t >= 0; --t)
    for (int e = 0; e < 6; ++e) {
      const std::int32_t a = c.vertex(t, HS_EDGE_END[e][0]), b = c.vertex(t, HS_EDGE_END[e][1]);
      lowest[{std::min(a, b), std::max(a, b)}] = t;
    }
  Rng rng(test::seed() + 150);
  Surface s, o, r, plain;
  for (int k = 0; k < 4; ++k) {
    const Hyperplane h = random_plane(rng, c);
    serial->slice(h, s);
    opencl->slice(h, o);
    read_back->slice(h, r);
    engines(c).serial->slice(h, plain);
    ASSERT_EQ(s.vertex_owner.size(), s.num_vertices());
    EXPECT_EQ(s.vertex_owner, o.vertex_owner);
    EXPECT_EQ(s.vertex_owner, r.vertex_owner);
    EXPECT_TRUE(plain.vertex_owner.empty());
    EXPECT_EQ(s.triangles, plain.triangles);
    EXPECT_EQ(s.position, plain.position);
    for (std::size_t v = 0; v < s.num_vertices(); ++v) {
      const std::uint32_t owner = s.vertex_owner[v];
      ASSERT_LT(owner >> 3, s.active_tets.size());
      ASSERT_LT(owner & 7u, 6u);
      if (v > 0) {
        ASSERT_GT(owner, s.vertex_owner[v - 1]) << "vertex " << v;
      }
      const std::int32_t t = s.active_tets[owner >> 3];
      const std::int32_t a = c.vertex(t, HS_EDGE_END[owner & 7u][0]), b = c.vertex(t, HS_EDGE_END[owner & 7u][1]);
      EXPECT_EQ(lowest.at({std::min(a, b), std::max(a, b)}), t) << "vertex " << v;
      const double sa = glm::dot(glm::dvec4(c.position[a]), glm::dvec4(h.normal)) - h.offset;
      const double sb = glm::dot(glm::dvec4(c.position[b]), glm::dvec4(h.normal)) - h.offset;
      EXPECT_LE(std::min(sa, sb), 1e-5) << "vertex " << v;
      EXPECT_GE(std::max(sa, sb), -1e-5) << "vertex " << v;
    }
  }
}

// Oracles that do not use the kernels: every output point is on H and on a crossed edge of
// its tetrahedron; there is one output vertex per crossed edge; a generic section of a closed
// complex is watertight and consistently oriented.
TEST_P(EngineOn, OutputLiesOnTheHyperplaneAndOnCrossedEdges) {
  const TetComplex& c = GetParam().get();
  Pair& e = engines(c);
  Rng rng(test::seed() + 200);
  Surface s;
  for (int k = 0; k < 6; ++k) {
    const Hyperplane h = random_plane(rng, c);
    e.opencl->slice(h, s);
    std::vector<float> side(c.num_vertices());
    for (std::int64_t v = 0; v < c.num_vertices(); ++v) {
      const glm::vec4 x = c.position[v];
      side[v] = h.normal.x * x.x + h.normal.y * x.y + h.normal.z * x.z + h.normal.w * x.w - h.offset;
    }
    std::set<std::pair<std::int32_t, std::int32_t>> crossed;
    for (std::int64_t t = 0; t < c.num_tets(); ++t)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          const std::int32_t a = c.vertex(t, i), b = c.vertex(t, j);
          if ((side[a] >= 0) != (side[b] >= 0)) crossed.insert({std::min(a, b), std::max(a, b)});
        }
    EXPECT_EQ(s.num_vertices(), crossed.size());
    // A closed complex has closed sections, an oriented one oriented sections.
    const SurfaceTopology top = analyze(s);
    if (GetParam().closed) {
      EXPECT_TRUE(top.watertight);
    }
    if (GetParam().orientable) {
      EXPECT_TRUE(top.oriented);
    }
    EXPECT_TRUE(top.orientable || !GetParam().orientable);
    for (std::size_t f = 0; f < s.num_triangles(); ++f) {
      const std::int32_t t = s.triangle_tet[f];
      for (int corner = 0; corner < 3; ++corner) {
        const glm::vec4 q = s.position[s.triangles[3 * f + corner]];
        const glm::dvec4 X = glm::dvec4(h.e1) * double(q.x) + glm::dvec4(h.e2) * double(q.y) +
                             glm::dvec4(h.e3) * double(q.z) + glm::dvec4(h.normal) * double(h.offset);
        ASSERT_NEAR(glm::dot(X, glm::dvec4(h.normal)), h.offset, 1e-4);
        double best = 1e30;
        for (int i = 0; i < 4; ++i)
          for (int j = i + 1; j < 4; ++j) {
            const std::int32_t a = c.vertex(t, i), b = c.vertex(t, j);
            if ((side[a] >= 0) == (side[b] >= 0)) continue;
            const glm::dvec4 xa(c.position[a]), xb(c.position[b]);
            const double u = std::clamp(glm::dot(X - xa, xb - xa) / glm::dot(xb - xa, xb - xa), 0.0, 1.0);
            best = std::min(best, glm::length(X - (xa + u * (xb - xa))));
          }
        ASSERT_LT(best, 1e-4) << "triangle " << f << " corner " << corner;
      }
    }
  }
}

// The shading normal the router gathers around an edge equals the brute-force average of the
// polygon normals of the tetrahedra whose polygon has that vertex; the routed hue likewise.
// The orientation of each tetrahedron of `ring` (the tetrahedra round one edge, the owner first)
// relative to the owner's, +1 or -1, by the vertex orders alone: across a shared facet two
// tetrahedra are coherent when they induce opposite orientations on it. Independent of tnext
// and of the engine's router.
std::map<std::int32_t, int> orientations_round(const TetComplex& c, const std::vector<std::int32_t>& ring) {
  // The facet opposite corner i of t, as its sorted vertex ids, and the orientation t induces
  // on it: (-1)^i times the parity of sorting the other three.
  const auto induced = [&](std::int32_t t, int i, std::array<std::int32_t, 3>& facet) {
    int k = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i) facet[k++] = c.vertex(t, j);
    int parity = (i % 2) ? -1 : 1;
    for (int x = 0; x < 3; ++x)
      for (int y = x + 1; y < 3; ++y)
        if (facet[x] > facet[y]) parity = -parity;
    std::sort(facet.begin(), facet.end());
    return parity;
  };
  std::map<std::array<std::int32_t, 3>, std::vector<std::pair<std::int32_t, int>>> by_facet;
  for (const std::int32_t t : ring)
    for (int i = 0; i < 4; ++i) {
      std::array<std::int32_t, 3> f{};
      const int o = induced(t, i, f);
      by_facet[f].push_back({t, o});
    }
  std::map<std::int32_t, int> rel{{ring.front(), 1}};
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [f, sides] : by_facet) {
      if (sides.size() != 2) continue;
      const auto [t, ot] = sides[0];
      const auto [u, ou] = sides[1];
      const auto it = rel.find(t), iu = rel.find(u);
      if (it != rel.end() && iu == rel.end()) rel[u] = it->second * (ot == -ou ? 1 : -1), grew = true;
      if (iu != rel.end() && it == rel.end()) rel[t] = iu->second * (ot == -ou ? 1 : -1), grew = true;
    }
  }
  return rel;
}

// The router's gathering itself: routed hue and polygon-normal shading (the normals of a
// complex without exact 4-normals), against sums made here from the triangles. On a
// non-orientable complex the router orients each member by its ring (the reversed members);
// here each tetrahedron is oriented against the owner by the vertex orders instead
// (orientations_round), and the hue is compared folded.
TEST_P(EngineOn, RoutedNormalsAndAnglesMatchBruteForce) {
  const bool fold = !GetParam().orientable;
  TetComplex c = GetParam().get();
  c.exact_normals = false;
  auto serial = make_engine(c, {Backend::Serial, -1, HueMode::Routed});
  Rng rng(test::seed() + 300);
  Surface s;
  for (int k = 0; k < 4; ++k) {
    const Hyperplane h = random_plane(rng, c);
    serial->slice(h, s);
    std::map<std::int32_t, glm::dvec3> poly;  // tetrahedron -> polygon normal
    std::map<std::int32_t, std::set<std::uint32_t>> corners;
    for (std::size_t f = 0; f < s.num_triangles(); ++f) {
      const glm::dvec3 a(s.position[s.triangles[3 * f]]), b(s.position[s.triangles[3 * f + 1]]),
          q(s.position[s.triangles[3 * f + 2]]);
      poly[s.triangle_tet[f]] += glm::cross(b - a, q - a);
      for (int i = 0; i < 3; ++i) corners[s.triangle_tet[f]].insert(s.triangles[3 * f + i]);
    }
    // Each surface vertex's tetrahedra, the first (the edge's owner: the lowest) first.
    std::vector<std::vector<std::int32_t>> around(s.num_vertices());
    for (const auto& [t, vs] : corners)
      for (std::uint32_t v : vs) around[v].push_back(t);
    for (std::size_t v = 0; v < s.num_vertices(); ++v) {
      glm::dvec3 sum(0.0);
      glm::dvec4 sum4(0.0);
      const std::map<std::int32_t, int> turned = fold ? orientations_round(c, around[v]) : std::map<std::int32_t, int>{};
      for (const std::int32_t t : around[v]) {
        const double sign = fold ? turned.at(t) : 1.0;
        sum += sign * poly[t];
        sum4 += sign * tet_normal4(glm::dvec4(c.position[c.vertex(t, 0)]), glm::dvec4(c.position[c.vertex(t, 1)]),
                                   glm::dvec4(c.position[c.vertex(t, 2)]), glm::dvec4(c.position[c.vertex(t, 3)]));
      }
      EXPECT_GT(glm::dot(glm::normalize(sum), glm::dvec3(s.normal[v])), 0.9999) << "vertex " << v;
      double theta = std::acos(std::clamp(glm::dot(glm::normalize(sum4), glm::dvec4(h.normal)), -1.0, 1.0));
      if (fold) theta = std::min(theta, M_PI - theta);
      EXPECT_NEAR(theta, s.normal[v].w, 2e-4) << "vertex " << v;
    }
  }
}

TEST_P(EngineOn, PapersVertexHueModeAgreesBetweenPaths) {
  const TetComplex& c = GetParam().get();
  auto a = make_engine(c, {Backend::Serial, -1, HueMode::Vertex});
  auto b = make_engine(c, {Backend::OpenCL, -1, HueMode::Vertex});
  Rng rng(test::seed() + 400);
  Surface x, y;
  const Hyperplane h = random_plane(rng, c);
  a->slice(h, x);
  b->slice(h, y);
  expect_same(x, y);
}

INSTANTIATE_TEST_SUITE_P(Complexes, EngineOn, ::testing::ValuesIn(cases()),
                         [](const auto& test_info) { return test_info.param.name; });

TEST(Engine, Sphere3SectionsAreRoundSpheres) {
  const TetComplex& c = test::sphere3(4);
  auto e = make_engine(c, {Backend::OpenCL});
  Rng rng(test::seed() + 500);
  Surface s;
  for (int k = 0; k < 6; ++k) {
    glm::dvec4 n(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const double d = rng.uniform(-0.85, 0.85);
    const Hyperplane h = Hyperplane::make(n, d);
    e->slice(h, s);
    const SurfaceTopology top = analyze(s);
    EXPECT_EQ(top.euler, 2);
    EXPECT_EQ(top.components, 1);
    EXPECT_TRUE(top.oriented);
    const double r = std::sqrt(1.0 - d * d);
    double err = 0.0;
    for (std::size_t v = 0; v < s.num_vertices(); ++v) {
      const glm::dvec3 p(s.position[v]);
      // Edge points lie on chords of S^3: a little inside, never outside.
      ASSERT_LT(glm::length(p), r + 1e-5);
      ASSERT_GT(std::sqrt(glm::dot(p, p) + d * d), 0.99);
      // Outward shading normals, angle acos(d) up to the chords.
      ASSERT_GT(glm::dot(glm::normalize(p), glm::dvec3(s.normal[v])), 0.95);
      // The ring's 4-normals average over about one edge (0.1 rad at level 4).
      ASSERT_NEAR(s.normal[v].w, std::acos(d), 0.12);
      err += std::abs(s.normal[v].w - std::acos(d));
    }
    EXPECT_LT(err / double(s.num_vertices()), 0.03);
  }
}

// The paper's Plates: two tori at w = 0.1, a genus-2 surface at Plate 4, a sphere at Plate 8.
TEST(Engine, Torus3PlatesHaveThePapersTopology) {
  const TetComplex& c = test::torus3(6500);
  auto e = make_engine(c, {Backend::OpenCL});
  Surface s;
  const struct { double w; std::int64_t euler, components; } plates[] = {{0.1, 0, 2}, {2.9, -2, 1}, {6.6, 2, 1}};
  for (const auto& p : plates) {
    e->slice(Hyperplane::make({0, 0, 0, 1}, p.w), s);
    const SurfaceTopology top = analyze(s);
    EXPECT_EQ(top.euler, p.euler) << "w = " << p.w;
    EXPECT_EQ(top.components, p.components) << "w = " << p.w;
    EXPECT_TRUE(top.watertight && top.oriented);
    // w = w0 gives plain (x, y, z): the section's points keep the complex's coordinates.
    for (std::size_t v = 0; v < s.num_vertices(); ++v) ASSERT_LE(std::abs(s.position[v].x), 7.01f);
  }
}

// The traffic a slice reports (the benchmark's read floor) is what it made: its active set and
// surface, the same on both paths; a small section reads a small part of what a large one does.
// The interval index a run of slices with one normal builds (engine/live_blocks.h) names the
// same live blocks as testing every block, for axis and seeded random normals and offsets all
// across the complex, including offsets where no block lives; and a sweep through it gives
// the same surfaces as a fresh engine for each offset.
TEST(Engine, IntervalIndexFindsTheSameLiveBlocks) {
  const TetComplex& c = test::torus3(20000);
  const ResidentComplex r = make_resident(c, HS_SCAN_BLOCK);
  Rng rng(test::seed() + 14);
  LiveBlocks indexed(r.block_box);
  std::size_t used = 0, checked = 0;
  for (int k = 0; k < 6; ++k) {
    const Hyperplane first = k < 2 ? Hyperplane::make({0, 0, k ? 1 : 0, k ? 0 : 1}, 0.0) : random_plane(rng, c);
    for (int j = 0; j < 40; ++j) {
      const double d = rng.uniform(-9.0, 9.0);
      const Hyperplane h = Hyperplane::make(glm::dvec4(first.normal), d);
      hs_plane H{};
      H.n = h.normal;
      H.d = h.offset;
      std::vector<hs_uint> scan;
      for (hs_uint b = 0; b < r.block_box.size() / 2; ++b)
        if (hs_block_straddles(r.block_box[2 * b], r.block_box[2 * b + 1], H.n, H.d)) scan.push_back(b);
      ASSERT_EQ(indexed.find(H), scan) << "normal " << k << " offset " << d;
      used += indexed.used_index();
      ++checked;
    }
  }
  EXPECT_GT(used, checked / 4);  // the rest: first slices of a normal, and large sections
  // A small section's second slice with a normal examines a few blocks only (at the size of
  // SliceTrafficDescribesTheSlice's mesh: 3,800 blocks).
  const ResidentComplex big = make_resident(test::torus3(150000), HS_SCAN_BLOCK);
  LiveBlocks fresh(big.block_box);
  hs_plane H{};
  H.n = glm::vec4(0, 0, 0, 1);
  H.d = 6.6f;
  fresh.find(H);
  EXPECT_FALSE(fresh.used_index());
  fresh.find(H);
  EXPECT_TRUE(fresh.used_index());
  EXPECT_LT(8 * fresh.examined(), big.block_box.size() / 2);
  // A look ahead (Backend::Auto's) and the slice's own find are one slice, not two.
  LiveBlocks ahead(big.block_box);
  const std::vector<hs_uint> first = ahead.look_ahead(H);
  EXPECT_EQ(ahead.find(H), first);
  EXPECT_FALSE(ahead.used_index());
  EXPECT_EQ(ahead.find(H), first);
  EXPECT_TRUE(ahead.used_index());
  // From its second slice with one normal an engine also keeps that normal's heights n.x
  // (classification and side values by a subtraction, sub-blocks skipped by their range of
  // heights): the same bits as a fresh engine, and on the oblique normal, where the boxes'
  // bound is loose, fewer tetrahedra classified.
  for (const Backend backend : {Backend::Serial, Backend::OpenCL}) {
    auto swept = make_engine(c, {backend});
    Surface a, b;
    std::size_t kept_classified = 0, fresh_classified = 0;
    for (const glm::dvec4 n : {glm::dvec4(0, 0, 0, 1), glm::dvec4(0.3, -0.5, 0.2, 0.78)})
      for (const double w : {-6.8, -6.0, 0.1, 2.9, 6.6, 7.5}) {
        swept->slice(Hyperplane::make(n, w), a);
        auto once = make_engine(c, {backend});
        once->slice(Hyperplane::make(n, w), b);
        ASSERT_EQ(a.triangles, b.triangles) << w;
        ASSERT_EQ(a.position, b.position) << w;
        ASSERT_EQ(a.normal, b.normal) << w;
        if (n.x != 0 && w > -6.0) {  // the normal's second slice on
          kept_classified += swept->last_traffic().classified;
          fresh_classified += once->last_traffic().classified;
        }
      }
    EXPECT_LT(kept_classified, fresh_classified) << swept->backend();
  }
}

// Backend::Auto runs a small section on the sequential path and a large one on the OpenCL
// path (kAutoSerialBelow live tetrahedra), and gives what that path gives.
TEST(Engine, AutoPicksThePathBySize) {
  const TetComplex& c = test::torus3(150000);
  EngineOptions o{Backend::Auto};
  o.auto_opencl_after_ms = 0;  // the OpenCL path from the start
  auto automatic = make_engine(c, o);
  Pair& e = engines(c);
  Surface a, b;
  for (const double w : {6.6, 2.9}) {
    const Hyperplane h = Hyperplane::make({0, 0, 0, 1}, w);
    automatic->slice(h, a);
    const bool small = automatic->last_traffic().live_tets < 65536;
    EXPECT_EQ(automatic->backend(), small ? "serial" : "opencl") << "w = " << w;
    EXPECT_EQ(small, w > 5.0);
    (small ? e.serial : e.opencl)->slice(h, b);
    ASSERT_EQ(a.triangles, b.triangles);
    ASSERT_EQ(a.position.size(), b.position.size());
    for (std::size_t v = 0; v < a.position.size(); ++v) ASSERT_EQ(a.position[v], b.position[v]) << v;
  }
}

// Backend::Auto rents before it buys: large slices run on the sequential path until they have
// cost PoCL's start-up (EngineOptions::auto_opencl_after_ms), then on the OpenCL path, with
// the same triangles either way.
TEST(Engine, AutoStartsOpenClOnceItPays) {
  const TetComplex& c = test::torus3(150000);
  EngineOptions o{Backend::Auto};
  o.auto_opencl_after_ms = 1e-3;  // the first large slice pays it
  auto automatic = make_engine(c, o);
  Pair& e = engines(c);
  Surface a, b;
  const Hyperplane h = Hyperplane::make({0, 0, 0, 1}, 2.9);
  automatic->slice(h, a);
  EXPECT_EQ(automatic->backend(), "serial");
  automatic->slice(h, a);
  EXPECT_EQ(automatic->backend(), "opencl");
  e.serial->slice(h, b);
  ASSERT_EQ(a.triangles, b.triangles);
  o.auto_opencl_after_ms = 1e9;  // never, for slices
  auto patient = make_engine(c, o);
  for (int k = 0; k < 3; ++k) patient->slice(h, a);
  EXPECT_EQ(patient->backend(), "serial");
}

TEST(Engine, SliceTrafficDescribesTheSlice) {
  const TetComplex& c = test::torus3(150000);
  auto serial = make_engine(c, {Backend::Serial});
  auto opencl = make_engine(c, {Backend::OpenCL});
  Surface s;
  double small = 0, large = 0;
  for (const double w : {2.9, 6.6}) {
    for (Engine* e : {serial.get(), opencl.get()}) {
      e->slice(Hyperplane::make({0, 0, 0, 1}, w), s);
      const SliceTraffic& t = e->last_traffic();
      EXPECT_EQ(t.active, s.active_tets.size()) << e->backend();
      EXPECT_EQ(t.triangles, s.num_triangles());
      EXPECT_EQ(t.surface_vertices, s.num_vertices());
      EXPECT_EQ(t.tets, std::size_t(c.num_tets()));
      EXPECT_GE(t.live_tets, t.active);
      EXPECT_GE(t.classified, t.active);
      EXPECT_LE(t.classified, t.live_tets);
      // The pass over every vertex runs on the first slice with a normal when the live blocks
      // are large; the second keeps the normal's heights instead (docs/DESIGN.md).
      EXPECT_EQ(t.vertex_pass, w < 5.0 && 8 * t.live_tets >= t.vertices) << "w = " << w;
      (w < 5.0 ? large : small) = slice_bytes_read(t);
    }
    EXPECT_EQ(serial->last_traffic().live_tets, opencl->last_traffic().live_tets);
  }
  EXPECT_LT(small, 0.5 * large);
  EXPECT_GE(opencl->parallelism(), 1u);
  EXPECT_EQ(serial->parallelism(), 1u);
}

TEST(Engine, StructuredHyperplanes) {
  const TetComplex& c = test::sphere3(3);
  Pair& e = engines(c);
  Surface a, b;
  auto check = [&](const Hyperplane& h, const char* what) {
    e.serial->slice(h, a);
    e.opencl->slice(h, b);
    expect_same(a, b);
    for (const auto& p : a.position)
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(p[k])) << what;
    const SurfaceTopology top = analyze(a);
    if (a.num_triangles() > 0) {
      EXPECT_TRUE(top.watertight && top.oriented) << what;
    }
    return top;
  };
  const glm::vec4 x0 = c.position[0], x1 = c.position[c.vertex(0, 1) == 0 ? c.vertex(0, 0) : c.vertex(0, 1)];
  // Through a vertex.
  check(Hyperplane::make({0.3, -0.2, 0.5, 0.7}, glm::dot(glm::dvec4(0.3, -0.2, 0.5, 0.7) / glm::length(glm::dvec4(0.3, -0.2, 0.5, 0.7)), glm::dvec4(x0))), "vertex");
  // Containing an edge: the normal is orthogonal to the edge.
  {
    const glm::dvec4 dir = glm::dvec4(x1 - x0);
    glm::dvec4 n(0.1, 0.7, -0.3, 0.2);
    n -= glm::dot(n, dir) / glm::dot(dir, dir) * dir;
    check(Hyperplane::make(n, glm::dot(glm::normalize(n), glm::dvec4(x0))), "edge");
  }
  // Parallel to a facet (through its three vertices).
  {
    const glm::dvec4 p0(c.position[c.vertex(5, 0)]), p1(c.position[c.vertex(5, 1)]), p2(c.position[c.vertex(5, 2)]);
    glm::dvec4 u = p1 - p0, w = p2 - p0, n(0.2, 0.4, 0.6, 0.8);
    w -= glm::dot(w, u) / glm::dot(u, u) * u;
    n -= glm::dot(n, u) / glm::dot(u, u) * u;
    n -= glm::dot(n, w) / glm::dot(w, w) * w;
    check(Hyperplane::make(n, glm::dot(glm::normalize(n), p0)), "facet");
  }
  // Tangent at the north pole, and missing the manifold entirely.
  check(Hyperplane::make({0, 0, 0, 1}, 1.0), "tangent");
  const SurfaceTopology none = check(Hyperplane::make({0, 0, 0, 1}, 1.5), "missing");
  EXPECT_EQ(a.num_triangles(), 0u);
  EXPECT_EQ(none.vertices, 0);
}

// Colours and shading true to the manifold: at the paper's size, on the Plate 4 section, every
// section vertex is mapped to the analytic 3-torus (its angles recovered from its point in
// R^4) and compared with the exact 4-normal there: the orientation angle (hue) and the
// section's normal in H (shading). The default modes, with the exact vertex 4-normals the
// mesher takes from phi, meet the targets: hue error mean <= 1.5 degrees, shading <= 5.
TEST(Torus3, DefaultColoursAndShadingAreTrueToTheManifold) {
  const TetComplex& c = test::torus3(6500);
  ASSERT_TRUE(c.exact_normals);
  const double a = 4.0, b = 2.0, w0 = 2.9;
  const Model m = make_torus3(a, b);
  struct Error { double hue = 0, shading = 0; };
  auto measure = [&](const TetComplex& complex, HueMode mode) {
    auto e = make_engine(complex, {Backend::OpenCL, -1, mode});
    Surface s;
    e->slice(Hyperplane::make({0, 0, 0, 1}, w0), s);
    Error err;
    for (std::size_t k = 0; k < s.num_vertices(); ++k) {
      const glm::dvec4 x(s.position[k].x, s.position[k].y, s.position[k].z, w0);
      const double al = std::atan2(x.w, x.x), R = std::hypot(x.x, x.w), ps = std::atan2(x.y, R - a),
                   r = std::hypot(R - a, x.y), th = std::atan2(x.z, r - b);
      glm::dvec4 d1[3], d2[3][3];
      m.phi->derivatives({th, ps, al}, d1, d2);
      glm::dvec4 n = tet_normal4(glm::dvec4(0.0), d1[0], d1[1], d1[2]);
      n /= glm::length(n);
      err.hue += std::abs(double(s.normal[k].w) - std::acos(std::clamp(n.w, -1.0, 1.0))) * 180.0 / M_PI;
      const glm::dvec3 want = glm::normalize(glm::dvec3(n)), got = glm::normalize(glm::dvec3(s.normal[k]));
      err.shading += std::acos(std::clamp(std::abs(glm::dot(want, got)), 0.0, 1.0)) * 180.0 / M_PI;
    }
    err.hue /= double(s.num_vertices());
    err.shading /= double(s.num_vertices());
    return err;
  };
  const Error best = measure(c, HueMode::Auto);
  EXPECT_LE(best.hue, 1.5);
  EXPECT_LE(best.shading, 5.0);
  TetComplex averaged = c;  // what a complex without phi gets
  compute_vertex_normals(averaged);
  averaged.exact_normals = false;
  const Error routed = measure(averaged, HueMode::Routed), vertex = measure(averaged, HueMode::Vertex);
  EXPECT_LT(best.hue, routed.hue);
  EXPECT_LT(best.hue, vertex.hue);
  EXPECT_LT(best.shading, routed.shading);
  RecordProperty("hue_auto_exact", std::to_string(best.hue));
  RecordProperty("shading_exact", std::to_string(best.shading));
  RecordProperty("hue_routed_averaged", std::to_string(routed.hue));
  RecordProperty("hue_vertex_averaged", std::to_string(vertex.hue));
  RecordProperty("shading_polygons", std::to_string(routed.shading));
}

// A non-orientable manifold: the Klein bottle times a circle, as the spun figure-8 Klein
// bottle. validate() accepts it as non-orientable and names a loop of tetrahedra around which
// orientation reverses; a hyperplane w = w0 with small w0 cuts the spun Klein bottle in two
// Klein bottles (two components, Euler characteristic 0, not orientable), and near the top
// in a sphere. Both paths agree to the parity tolerances, the router aligning the normals it
// gathers across orientation-reversing gluings.
TEST(Klein3, IsNonOrientableAndItsLowSectionsAreTwoKleinBottles) {
  SiteOptions o;
  o.sites = 6500;
  o.seed = test::seed();
  const TetComplex c = mesh_model(make_klein3(), o);
  const Validation v = validate(c);
  ASSERT_TRUE(v.ok) << v.error;
  EXPECT_FALSE(v.topology.orientable);
  EXPECT_FALSE(v.topology.oriented);
  EXPECT_TRUE(v.topology.closed);
  EXPECT_EQ(v.topology.euler, 0);
  // The loop: consecutive tetrahedra glued (the last to the first), an odd number of the
  // gluings on it even.
  const std::vector<std::int64_t>& loop = v.topology.orientation_loop;
  ASSERT_GE(loop.size(), 2u);
  int even = 0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const std::int64_t t = loop[k], u = loop[(k + 1) % loop.size()];
    int facet = -1;
    for (int i = 0; i < 4; ++i)
      if (c.neighbour(t, i) == u) facet = i;
    ASSERT_GE(facet, 0) << "tetrahedra " << t << " and " << u << " of the loop are not glued";
    even += c.gluing(t, facet).sign() > 0;
  }
  EXPECT_EQ(even % 2, 1);
  auto serial = make_engine(c, {Backend::Serial});
  auto opencl = make_engine(c, {Backend::OpenCL});
  EXPECT_TRUE(serial->folded_hue() && opencl->folded_hue());
  EXPECT_FALSE(make_engine(test::torus3(1000), {Backend::Serial})->folded_hue());
  struct Expect { double w0; std::int64_t components, euler; bool orientable; };
  for (const Expect& e : {Expect{0.5, 2, 0, false}, Expect{2.0, 2, 0, false}, Expect{8.0, 1, 2, true}}) {
    const Hyperplane h = Hyperplane::make({0, 0, 0, 1}, e.w0);
    Surface a, b;
    serial->slice(h, a);
    opencl->slice(h, b);
    ASSERT_EQ(a.triangles, b.triangles) << e.w0;
    for (std::size_t k = 0; k < a.position.size(); ++k) {
      ASSERT_NEAR(glm::length(a.position[k] - b.position[k]), 0.0f, kPositionTol) << e.w0;
      ASSERT_NEAR(glm::length(glm::vec3(a.normal[k]) - glm::vec3(b.normal[k])), 0.0f, kNormalTol) << e.w0;
      ASSERT_NEAR(a.normal[k].w, b.normal[k].w, kAngleTol) << e.w0;
    }
    const SurfaceTopology top = analyze(b);
    // The hue is the folded angle: defined up to theta <-> pi - theta on this manifold.
    for (const glm::vec4& n : b.normal) ASSERT_LE(n.w, 0.5f * float(M_PI) + 1e-6f) << e.w0;
    EXPECT_TRUE(top.watertight) << e.w0;
    EXPECT_EQ(top.components, e.components) << e.w0;
    EXPECT_EQ(top.euler, e.euler) << e.w0;
    EXPECT_EQ(top.orientable, e.orientable) << e.w0;
  }
}

// Colours on a non-orientable manifold, true to its normal line: klein3 at the paper's size,
// the section w = 0.5. Each section vertex lies on an edge of a tetrahedron; its point of P is
// the edge's interpolated parameters (the far end brought next to the near one through the
// face pairings), and phi's 4-normal there, with either sign, is compared with the folded hue
// min(theta, pi - theta) and, as a line, with the shading normal. With the exact normal lines
// (each edge aligning its second vertex's sign with its first's) the hue meets the target,
// <= 1.5 degrees on average (0.47, against 2.69 with averaged normals, seed 1); the shading,
// 7.8 degrees against 19.3, is held by the mesh's resolution of the figure 8's lobes
// (curvature about 2 at edges of about 1.3): 3.2 at 20,000 sites, 1.5 at 60,000.
TEST(Klein3, FoldedHueAndShadingAreTrueToTheNormalLine) {
  const Model m = make_klein3();
  const BoxFaces& box = *m.domain.box;
  SiteOptions o;
  o.seed = test::seed();
  const TetComplex c = mesh_model(m, o);
  ASSERT_TRUE(c.exact_normals);
  const double w0 = 0.5;
  struct Error {
    double hue = 0, shading = 0;
  };
  auto near_copy = [&](const glm::dvec3& from, glm::dvec3 p) {
    glm::dvec3 best = p;
    for (const Motion& g : neighbour_motions(box)) {
      const glm::dvec3 q = g.apply(box, p);
      if (glm::length(q - from) < glm::length(best - from)) best = q;
    }
    return best;
  };
  auto measure = [&](const TetComplex& complex) {
    auto e = make_engine(complex, {Backend::OpenCL});
    Surface s;
    e->slice(Hyperplane::make({0, 0, 0, 1}, w0), s);
    std::vector<char> seen(s.num_vertices(), 0);
    Error err;
    std::size_t n = 0;
    for (std::size_t tri = 0; tri < s.num_triangles(); ++tri) {
      const std::int32_t* v = &complex.tet_vertices[4 * std::size_t(s.triangle_tet[tri])];
      for (int corner = 0; corner < 3; ++corner) {
        const std::uint32_t k = s.triangles[3 * tri + corner];
        if (seen[k]) continue;
        seen[k] = 1;
        // The tetrahedron's edge this vertex lies on: the crossed one whose point it is.
        double best = 1e9;
        glm::dvec3 p;
        for (int i = 0; i < 4; ++i)
          for (int j = i + 1; j < 4; ++j) {
            const glm::dvec4 xa(complex.position[v[i]]), xb(complex.position[v[j]]);
            if ((xa.w - w0) * (xb.w - w0) > 0.0 || xa.w == xb.w) continue;
            const double t = (w0 - xa.w) / (xb.w - xa.w);
            const glm::dvec3 q = glm::dvec3(xa + (xb - xa) * t);
            const double d = glm::length(q - glm::dvec3(s.position[k]));
            if (d >= best) continue;
            best = d;
            const glm::dvec3 pa(complex.param[v[i]]), pb = near_copy(pa, glm::dvec3(complex.param[v[j]]));
            p = pa + (pb - pa) * t;
          }
        glm::dvec4 d1[3], d2[3][3];
        m.phi->derivatives(wrap_into(box, p), d1, d2);
        glm::dvec4 normal = tet_normal4(glm::dvec4(0.0), d1[0], d1[1], d1[2]);
        normal /= glm::length(normal);
        const double theta = std::acos(std::clamp(normal.w, -1.0, 1.0));
        err.hue += std::abs(double(s.normal[k].w) - std::min(theta, M_PI - theta)) * 180.0 / M_PI;
        const glm::dvec3 want = glm::normalize(glm::dvec3(normal)), got = glm::normalize(glm::dvec3(s.normal[k]));
        err.shading += std::acos(std::clamp(std::abs(glm::dot(want, got)), 0.0, 1.0)) * 180.0 / M_PI;
        ++n;
      }
    }
    EXPECT_GT(n, 1000u);
    err.hue /= double(n);
    err.shading /= double(n);
    return err;
  };
  const Error exact = measure(c);
  EXPECT_LE(exact.hue, 1.5);
  EXPECT_LE(exact.shading, 10.0);
  TetComplex averaged = c;  // what the mesher gave non-orientable models before
  compute_vertex_normals(averaged);
  averaged.exact_normals = false;
  const Error before = measure(averaged);
  EXPECT_LT(2.0 * exact.hue, before.hue);
  EXPECT_LT(2.0 * exact.shading, before.shading);
  RecordProperty("hue_exact", std::to_string(exact.hue));
  RecordProperty("shading_exact", std::to_string(exact.shading));
  RecordProperty("hue_averaged", std::to_string(before.hue));
  RecordProperty("shading_averaged", std::to_string(before.shading));
}

// A manifold with boundary: the graph of x^2 + y^2 + z^2 over [-1, 1]^3 (a ball). Its
// sections w = w0 are the spheres of radius sqrt(w0) clipped by the box, with the topology
// that predicts: a sphere inside the box, a sphere less six discs once it meets the six faces,
// eight corner discs beyond sqrt(2), nothing beyond sqrt(3). Both paths agree; the section's
// boundary is the section of the manifold's boundary: its boundary edges are exactly the
// crossed boundary facets, and they lie on the box.
TEST(Graph3, SectionsAreTheClippedSpheresWithTheirBoundaryOnTheBox) {
  SiteOptions o;
  o.sites = 5000;
  o.seed = test::seed();
  const TetComplex c = mesh_model(make_graph3(), o);
  const Validation v = validate(c);
  ASSERT_TRUE(v.ok) << v.error;
  EXPECT_EQ(v.topology.euler, 1);
  EXPECT_EQ(v.topology.boundary_euler, 2);
  auto serial = make_engine(c, {Backend::Serial});
  auto opencl = make_engine(c, {Backend::OpenCL});
  double longest2 = 0.0;  // the longest edge, squared: bounds the chord error of |p|^2
  for (std::int64_t t = 0; t < c.num_tets(); ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const glm::vec4 d = c.position[c.vertex(t, i)] - c.position[c.vertex(t, j)];
        longest2 = std::max(longest2, double(glm::dot(glm::vec3(d), glm::vec3(d))));
      }
  struct Expect { double w0; std::int64_t euler, components, curves; };
  for (const Expect& e : {Expect{0.5, 2, 1, 0}, Expect{1.2, -4, 1, 6}, Expect{1.8, -4, 1, 6}, Expect{2.5, 8, 8, 8},
                          Expect{3.2, 0, 0, 0}}) {
    const Hyperplane h = Hyperplane::make({0, 0, 0, 1}, e.w0);
    Surface a, b;
    serial->slice(h, a);
    opencl->slice(h, b);
    ASSERT_EQ(a.triangles, b.triangles) << e.w0;
    for (std::size_t k = 0; k < a.position.size(); ++k)
      ASSERT_NEAR(glm::length(a.position[k] - b.position[k]), 0.0f, kPositionTol) << e.w0;
    const SurfaceTopology top = analyze(b);
    EXPECT_EQ(top.euler, e.euler) << e.w0;
    EXPECT_EQ(top.components, e.components) << e.w0;
    EXPECT_EQ(top.boundary_curves, e.curves) << e.w0;
    EXPECT_EQ(top.watertight, e.curves == 0) << e.w0;
    EXPECT_TRUE(top.manifold && top.oriented) << e.w0;
    // On the sphere within the chord error, inside the box.
    for (const glm::vec4& p : b.position) {
      const double r2 = glm::dot(glm::vec3(p), glm::vec3(p));
      EXPECT_LE(r2, e.w0 + 1e-5) << e.w0;
      EXPECT_GE(r2, e.w0 - longest2 / 4 - 1e-5) << e.w0;
    }
    // Boundary edges: one per crossed boundary facet, on a face of the box.
    std::int64_t crossed = 0;
    for (std::int64_t t = 0; t < c.num_tets(); ++t)
      for (int i = 0; i < 4; ++i) {
        if (c.neighbour(t, i) >= 0) continue;
        int above = 0;
        for (int j = 0; j < 4; ++j)
          if (j != i) above += c.position[c.vertex(t, j)].w - float(e.w0) >= 0.0f;
        crossed += above == 1 || above == 2;
      }
    EXPECT_EQ(top.boundary_edges, crossed) << e.w0;
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (std::size_t f = 0; f < b.num_triangles(); ++f)
      for (int i = 0; i < 3; ++i) {
        std::uint32_t x = b.triangles[3 * f + i], y = b.triangles[3 * f + (i + 1) % 3];
        ++uses[{std::min(x, y), std::max(x, y)}];
      }
    for (const auto& [edge, n] : uses) {
      if (n != 1) continue;
      for (std::uint32_t q : {edge.first, edge.second}) {
        const glm::vec4& p = b.position[q];
        EXPECT_NEAR(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 1.0f, 1e-5f) << e.w0;
      }
    }
  }
}

// The polygon step's derived tables against the masks they are derived from: a wrong entry
// would drop or repeat an edge point of some case.
TEST(SliceTables, CrossedEdgeListsAndLowestBitsFollowTheMasks) {
  for (hs_uint c = 0; c < 16; ++c) {
    const hs_uint mask = HS_CASE_CROSSED[c];
    ASSERT_EQ(HS_CASE_NCROSSED[c], hs_popcount6(mask)) << "case " << c;
    EXPECT_EQ(HS_CASE_NCROSSED[c], HS_CASE_TRIANGLES[c] == 0 ? 0u : HS_CASE_TRIANGLES[c] + 2u) << "case " << c;
    hs_uint listed = 0, last = 0;
    for (hs_uint k = 0; k < HS_CASE_NCROSSED[c]; ++k) {
      const hs_uint e = HS_CASE_CROSSED_LIST[c][k];
      EXPECT_TRUE((mask >> e) & 1u) << "case " << c << " lists edge " << e;
      if (k > 0) {
        EXPECT_GT(e, last) << "case " << c;
      }
      listed |= 1u << e;
      last = e;
    }
    EXPECT_EQ(listed, mask) << "case " << c;
    // The triangle step's word: the count and every listed edge of the case's triangles.
    const hs_uint word = HS_CASE_TRIANGLE_WORD[c];
    ASSERT_EQ(word & 15u, HS_CASE_TRIANGLES[c]) << "case " << c;
    for (hs_uint i = 0; i < 3 * HS_CASE_TRIANGLES[c]; ++i)
      EXPECT_EQ(hs_word_edge(word, i), HS_CASE_EDGES[c][i]) << "case " << c << ", corner " << i;
  }
  // Every 6-bit mask (owned edges) and 32-bit ones (cut masks of sub-blocks) up to bit 31.
  std::vector<hs_uint> masks;
  for (hs_uint m = 1; m < 64; ++m) masks.push_back(m);
  for (hs_uint b = 0; b < 32; ++b) masks.insert(masks.end(), {1u << b, 0xFFFFFFFFu << b, (1u << b) | 0x80000000u});
  for (const hs_uint m : masks) {
    const hs_uint e = hs_lowest_bit(m);
    ASSERT_LT(e, 32u) << m;
    EXPECT_TRUE((m >> e) & 1u) << m;
    EXPECT_EQ(e == 0 ? 0u : m & ((1u << e) - 1u), 0u) << m;
  }
}

// The ring walk's tables are cell_tuple.h's tnext and labels, tabulated on permutation
// indices: every entry against the functions they stand for.
TEST(Ring, TablesTabulateTnext) {
  for (hs_uint l = 0; l < 24; ++l) {
    const hs_uint labels = HS_PERM_BY_INDEX[l];
    ASSERT_EQ(hs_perm_index(labels), l);
    for (hs_uint g = 0; g < 24; ++g)
      EXPECT_EQ(HS_TNEXT_BY_INDEX[l][g], hs_perm_index(hs_tnext_labels(labels, HS_PERM_BY_INDEX[g])))
          << "labels " << l << ", gluing " << g;
    EXPECT_EQ(HS_LABELS_FACET[l], hs_perm_image(labels, 3u)) << l;
    EXPECT_EQ(HS_LABELS_EDGE[l], HS_EDGE_OF[hs_perm_image(labels, 0u)][hs_perm_image(labels, 1u)]) << l;
    const hs_uint swapped = hs_perm_make(hs_perm_image(labels, 0u), hs_perm_image(labels, 1u),
                                         hs_perm_image(labels, 3u), hs_perm_image(labels, 2u));
    EXPECT_EQ(l ^ 1u, hs_perm_index(swapped)) << l;  // p2 and p3 swapped
  }
  for (hs_uint e = 0; e < 6; ++e) {
    EXPECT_EQ(HS_EDGE_TUPLE_INDEX[e], hs_perm_index(HS_EDGE_TUPLE[e])) << e;
    EXPECT_EQ(HS_LABELS_EDGE[HS_EDGE_TUPLE_INDEX[e]], e) << e;
  }
}

// The router's arc cosine against the double-precision one over a dense grid of [-1, 1] and
// the floats next to its ends, where acos is steepest: within its stated 1e-6 rad, exact at
// the ends, and never increasing (neighbouring angles keep their order, so do the hues).
TEST(Shade, ArcCosineWithinItsBound) {
  std::vector<float> xs;
  for (int i = -1000000; i <= 1000000; ++i) xs.push_back(float(i) / 1000000.0f);
  for (float x = 1.0f, k = 0; k < 4096; ++k) xs.push_back(x = std::nextafter(x, 0.0f));
  for (float x = -1.0f, k = 0; k < 4096; ++k) xs.push_back(x = std::nextafter(x, 0.0f));
  std::sort(xs.begin(), xs.end());
  double worst = 0.0;
  float previous = HS_PI;
  for (const float x : xs) {
    const float a = hs_acos(x);
    worst = std::max(worst, std::abs(double(a) - std::acos(double(x))));
    ASSERT_LE(a, previous) << "at x = " << x;
    previous = a;
  }
  EXPECT_LE(worst, 1e-6);
  EXPECT_EQ(hs_acos(1.0f), 0.0f);
  EXPECT_EQ(hs_acos(-1.0f), HS_PI);
}

TEST(Engine, BadHyperplanesAreRefused) {
  EXPECT_THROW(Hyperplane::make({0, 0, 0, 0}, 1.0), ArgumentError);
  EXPECT_THROW(Hyperplane::make({NAN, 0, 0, 1}, 1.0), ArgumentError);
  EXPECT_THROW(Hyperplane::make({0, 0, 0, 1}, INFINITY), ArgumentError);
  const Hyperplane h = Hyperplane::make({0, 0, 0, 2}, 0.5);
  EXPECT_EQ(h.normal, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(h.e1, glm::vec4(1, 0, 0, 0));
  EXPECT_EQ(h.e2, glm::vec4(0, 1, 0, 0));
  EXPECT_EQ(h.e3, glm::vec4(0, 0, 1, 0));
  const Hyperplane g = Hyperplane::make({1, 2, 3, 4}, 0.0);
  for (const glm::vec4& e : {g.e1, g.e2, g.e3}) {
    EXPECT_NEAR(glm::dot(e, g.normal), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(e), 1.0f, 1e-6f);
  }
  EXPECT_NEAR(glm::dot(g.e1, g.e2), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace hs
