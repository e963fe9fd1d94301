// The self-check (docs/DESIGN.md, "Self-intersections"): double points of immersed complexes,
// the curves they leave in sections, and the embedded complexes that have none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "engine/double_points.h"
#include "engine/resident.h"
#include "meshing/description.h"
#include "meshing/mesher.h"
#include "test_support.h"
#include "topology/selfcheck.h"

namespace hs {
namespace {

const TetComplex& figure8_torus3(std::int64_t sites) { return test::described("figure8_torus3.toml", sites); }

SelfCheck check(const TetComplex& c, Backend b = Backend::OpenCL) {
  EngineOptions o;
  o.backend = b;
  auto e = make_engine(c, o);
  return run_selfcheck(*e);
}

// A seeded rigid motion of R^4: a random orthogonal matrix (Gram-Schmidt of Gaussian columns)
// and a translation.
TetComplex moved(const TetComplex& c, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  glm::dmat4 q;
  for (int i = 0; i < 4; ++i) {
    glm::dvec4 v(g(rng), g(rng), g(rng), g(rng));
    for (int j = 0; j < i; ++j) v -= glm::dot(v, q[j]) * q[j];
    q[i] = v / glm::length(v);
  }
  const glm::dvec4 shift(g(rng), g(rng), g(rng), g(rng));
  TetComplex out = c;
  for (auto& p : out.position) p = glm::vec4(q * glm::dvec4(p) + shift);
  for (auto& n : out.normal4) n = glm::vec4(q * glm::dvec4(n));
  return out;
}

TEST(SelfCheck, TheThreeSphereIsEmbeddedAtEveryLevelAndUnderRigidMotions) {
  for (int level = 1; level <= 3; ++level) {
    const SelfCheck s = check(test::sphere3(level));
    EXPECT_TRUE(s.embedded()) << "level " << level << ": " << s.pairs.size() << " pairs";
    EXPECT_TRUE(check(moved(test::sphere3(level), test::seed() + level)).embedded()) << "moved, level " << level;
  }
}

// The smooth 3-torus (a = 4, b = 2) is embedded; its PL complex is once the mesh resolves it.
// Sized by the image and Delaunay across the seams, the paper's 6,500 sites do (seeds 1, 2, 3
// in the closing figures, docs/PERFORMANCE.md); with the faces constrained and the paper's
// density, the long edges around the alpha circle cross (a few dozen pairs, each confirmed by
// EveryPairMeetsInDoublePrecision's oracle on torus3 at 2,000 sites). The check must say so,
// and not only "immersed" everywhere.
TEST(SelfCheck, TheThreeTorusIsEmbeddedOnceTheMeshResolvesIt) {
  const SelfCheck paper_size = check(test::torus3(6500));
  EXPECT_TRUE(paper_size.embedded()) << paper_size.pairs.size() << " pairs";
  EXPECT_GT(paper_size.candidates, 10000u) << "the hyperplane tests left pairs for the exact test to decide";
  const SelfCheck moved_paper = check(moved(test::torus3(6500), test::seed()));
  EXPECT_TRUE(moved_paper.embedded()) << "after a rigid motion: " << moved_paper.pairs.size() << " pairs";
  SiteOptions o;
  o.seed = test::seed();
  o.seams = Seams::Constrained;
  o.density = SiteDensity::Paper;
  const SelfCheck before = check(mesh_model(make_torus3(), o));
  EXPECT_FALSE(before.embedded());
}

TEST(SelfCheck, TheSpunFigure8TorusIsImmersedAlongTheSpunDoubleCircle) {
  const TetComplex& c = figure8_torus3(6500);
  const SelfCheck s = check(c);
  ASSERT_FALSE(s.embedded());
  // The figure-8 torus crosses itself along the circle of radius r = 2.5 about the axis at a = 6
  // in z = 0; spun about the plane x = 0 it is the 2-torus (sqrt(x^2 + w^2) - a)^2 + y^2 = r^2,
  // z = 0, of area 4 pi^2 a r. A coarse mesh can add small crossings of its own (the PL complex
  // does cross itself there: docs/DESIGN.md), so the test asks that most of the surface lies on
  // the torus within the chord error and that its area is the torus's.
  const double a = 6.0, r = 2.5, area = 4.0 * M_PI * M_PI * a * r;
  std::vector<double> off;
  for (const glm::vec4& p : s.surface.position) {
    const double rho = std::sqrt(double(p.x) * p.x + double(p.w) * p.w);
    off.push_back(std::abs(std::hypot(rho - a, double(p.y)) - r) + std::abs(double(p.z)));
  }
  std::sort(off.begin(), off.end());
  // The chord error of this mesh: edges of about 1.3 (median) on the figure 8's lobes of
  // curvature up to about 2 give kappa h^2 / 8 of about 0.4.
  EXPECT_LT(off[off.size() / 2], 0.3) << "median distance from the double torus";
  EXPECT_LT(off[off.size() * 3 / 4], 0.8) << "upper quartile";
  EXPECT_GT(s.area, 0.9 * area);
  EXPECT_LT(s.area, 1.4 * area);
  // One torus holds nearly all of it (the constrained faces left 168 components here): the
  // largest component has at least 95 % of the triangles.
  ASSERT_FALSE(s.components.empty());
  std::int64_t largest = 0;
  for (const auto& part : s.components) largest = std::max<std::int64_t>(largest, part.faces);
  EXPECT_GE(double(largest), 0.95 * double(s.surface.num_triangles()));
  // Its section at w = 0.1 is two figure-8 tori (s near 0 and pi), each crossing itself along
  // a circle of radius r: two closed curves of length 2 pi r.
  const CrossingCurves x = section_crossings(s.surface, Hyperplane::make({0, 0, 0, 1}, 0.1));
  ASSERT_GE(x.curves, 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(x.curve_closed[k]) << "curve " << k;
    EXPECT_NEAR(x.curve_length[k], 2 * M_PI * r, 0.15 * 2 * M_PI * r) << "curve " << k;
  }
}

TEST(SelfCheck, BothPathsFindTheSamePairsAndTheSamePoints) {
  const TetComplex& c = figure8_torus3(1500);
  EngineOptions o;
  auto cl = make_engine(c, o);
  o.backend = Backend::Serial;
  auto serial = make_engine(c, o);
  DoublePairs p, q;
  cl->double_pairs(p);
  serial->double_pairs(q);
  EXPECT_EQ(p.candidates, q.candidates);
  ASSERT_EQ(p.polygons.size(), q.polygons.size());
  ASSERT_FALSE(p.polygons.empty());
  for (std::size_t i = 0; i < p.polygons.size(); ++i) {
    ASSERT_EQ(p.polygons[i].a, q.polygons[i].a);
    ASSERT_EQ(p.polygons[i].b, q.polygons[i].b);
    ASSERT_EQ(p.polygons[i].key, q.polygons[i].key) << "pair " << i;
    ASSERT_EQ(p.polygons[i].x.size(), q.polygons[i].x.size());
    for (std::size_t j = 0; j < p.polygons[i].x.size(); ++j)
      EXPECT_LT(glm::length(p.polygons[i].x[j] - q.polygons[i].x[j]), 1e-5f) << "pair " << i << " vertex " << j;
  }
}

TEST(SelfCheck, TheTreeFindsWhatBruteForceFinds) {
  for (const TetComplex* c : {&figure8_torus3(1500), &test::klein3(800), &test::torus3(800)}) {
    const ResidentComplex r = make_resident(*c, 256);
    const std::vector<hs_float4> pos = jittered_positions(r.position, r.tets);
    const DoublePairSearch tree = search_double_pairs(make_double_point_index(pos, r.tets), pos, r.tets);
    const DoublePairSearch brute = brute_force_double_pairs(pos, r.tets);
    EXPECT_EQ(tree.candidates, brute.candidates) << c->provenance;
    EXPECT_EQ(tree.hits, brute.hits) << c->provenance;
  }
}

// An independent oracle: every reported pair does meet, by a double-precision solve (glm's
// inverse, not the kernels' Cramer rule) of some edge against the other tetrahedron.
TEST(SelfCheck, EveryPairMeetsInDoublePrecision) {
  for (const TetComplex* c : {&figure8_torus3(1500), &test::torus3(2000)}) {
    const ResidentComplex r = make_resident(*c, 256);
    const std::vector<hs_float4> pos = jittered_positions(r.position, r.tets);
    const DoublePairSearch found = search_double_pairs(make_double_point_index(pos, r.tets), pos, r.tets);
    for (const auto& [a, b] : found.hits) {
      const hs_int4 ta = r.tets[a], tb = r.tets[b];
      const glm::dvec4 A[4] = {pos[ta.x], pos[ta.y], pos[ta.z], pos[ta.w]};
      const glm::dvec4 B[4] = {pos[tb.x], pos[tb.y], pos[tb.z], pos[tb.w]};
      double best = -1.0;
      for (int s = 0; s < 2; ++s) {
        const glm::dvec4* P = s ? B : A;
        const glm::dvec4* Q = s ? A : B;
        for (int i = 0; i < 4; ++i)
          for (int j = i + 1; j < 4; ++j) {
            const glm::dmat4 m(P[j] - P[i], Q[0] - Q[1], Q[0] - Q[2], Q[0] - Q[3]);
            if (std::abs(glm::determinant(m)) < 1e-300) continue;
            const glm::dvec4 u = glm::inverse(m) * (Q[0] - P[i]);
            best = std::max(best, std::min({u[0], 1 - u[0], u[1], u[2], u[3], 1 - u[1] - u[2] - u[3]}));
          }
      }
      for (int fa = 0; fa < 4; ++fa)
        for (int fb = 0; fb < 4; ++fb) {
          glm::dvec4 x[3], y[3];
          for (int i = 0, m = 0, n = 0; i < 4; ++i) {
            if (i != fa) x[m++] = A[i];
            if (i != fb) y[n++] = B[i];
          }
          const glm::dmat4 m(x[1] - x[0], x[2] - x[0], y[0] - y[1], y[0] - y[2]);
          if (std::abs(glm::determinant(m)) < 1e-300) continue;
          const glm::dvec4 u = glm::inverse(m) * (y[0] - x[0]);
          best = std::max(best, std::min({u[0], u[1], 1 - u[0] - u[1], u[2], u[3], 1 - u[2] - u[3]}));
        }
      // The margin allows float rounding.
      EXPECT_GT(best, -1e-4) << c->provenance << ": pair " << a << " " << b;
    }
  }
}

TEST(SelfCheck, TheKleinBottleTimesACircleCrossesItselfInEverySection) {
  const SelfCheck s = check(test::klein3(6500));
  ASSERT_FALSE(s.embedded());
  // The section at small w is two figure-8 Klein bottles, each crossing itself along a circle.
  const CrossingCurves x = section_crossings(s.surface, Hyperplane::make({0, 0, 0, 1}, 0.1));
  ASSERT_GE(x.curves, 2u);
  EXPECT_TRUE(x.curve_closed[0]);
  EXPECT_GT(x.curve_length[1], 0.5 * 2 * M_PI * 2.5);
}

TEST(SelfCheck, NearMissesFlagTheTwoToriBeforeTheyJoin) {
  // torus3 along w: two tori that the index-1 point near w = 1 joins; just below it the two
  // come within a mesh size of each other, far below it they are far apart.
  auto e = make_engine(test::torus3(6500), {});
  Surface s;
  e->slice(Hyperplane::make({0, 0, 0, 1}, 0.1), s);
  EXPECT_TRUE(find_near_misses(s, 2.0).empty());
  // How close "just below" is depends on the mesh there: the first of these levels with a near
  // miss must name the two tori.
  std::vector<NearMiss> near;
  for (double w : {0.95, 0.97, 0.98, 0.99, 0.995, 0.999}) {
    e->slice(Hyperplane::make({0, 0, 0, 1}, w), s);
    ASSERT_EQ(analyze(s).components, 2) << "w = " << w;
    near = find_near_misses(s, 2.0);
    if (!near.empty()) break;
  }
  ASSERT_FALSE(near.empty());
  EXPECT_EQ(near[0].component_a, 0);
  EXPECT_EQ(near[0].component_b, 1);
  EXPECT_LT(near[0].distance, 2.0 * near[0].mesh_size);
}

TEST(SelfCheck, Cli) {
  const std::string f8 = test::dir() + "/f8_cli.hsc";
  ASSERT_EQ(test::run("mesh --model " + std::string(HS_SOURCE_DIR) + "/mesh/models/figure8_torus3.toml --sites 1500 -q -o " + f8).rc, 0);
  auto r = test::run("selfcheck " + f8 + " --json -o " + test::dir() + "/f8_doubles.vtp");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["embedded"].get<bool>());
  EXPECT_GT(j["pairs"].get<int>(), 0);
  EXPECT_GT(j["double_points"]["triangles"].get<int>(), 0);
  EXPECT_NE(test::slurp(test::dir() + "/f8_doubles.vtp").find("Name=\"w\""), std::string::npos);
  r = test::run("selfcheck " + f8);
  EXPECT_NE(r.out.find("immersed: "), std::string::npos) << r.out;
  r = test::run("slice " + f8 + " --offset 0.1 --crossings --json -o " + test::dir() + "/f8_section.vtp");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto k = nlohmann::json::parse(r.out);
  EXPECT_GE(k["self_intersection"]["curves"].get<int>(), 2);
  EXPECT_GT(k["self_intersection"]["length"].get<double>(), 10.0);
  const std::string vtp = test::slurp(test::dir() + "/f8_section.vtp");
  EXPECT_NE(vtp.find("<Lines>"), std::string::npos);
  EXPECT_NE(vtp.find("self_intersection"), std::string::npos);
  r = test::run("info " + f8 + " --selfcheck --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(r.out)["embedded"].get<bool>());
  // Sphere: embedded.
  const std::string s3 = test::dir() + "/s3_cli.hsc";
  ASSERT_EQ(test::run("mesh --model sphere3 --level 2 -q -o " + s3).rc, 0);
  r = test::run("selfcheck " + s3);
  EXPECT_NE(r.out.find(": embedded"), std::string::npos) << r.out;
  r = test::run("info " + s3 + " --selfcheck");
  EXPECT_NE(r.out.find("embedded in R^4"), std::string::npos) << r.out;
  r = test::run("info " + s3 + " --json");
  EXPECT_FALSE(nlohmann::json::parse(r.out).contains("embedded")) << "only when the check has been run";
  // Bad input: a missing file, a wrong extension.
  r = test::run("selfcheck " + test::dir() + "/no-such.hsc");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("no-such.hsc"), std::string::npos);
  r = test::run("selfcheck " + s3 + " -o " + test::dir() + "/doubles.jpg");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find(".vtp"), std::string::npos);
}

}  // namespace
}  // namespace hs
