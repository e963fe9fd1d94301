// The site generator: reproducible, matched on identified facets, denser where curvature is.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "files/progress_ticker.h"

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "meshing/sites.h"
#include "test_support.h"

namespace hs {
namespace {

SiteSet torus_sites(std::int64_t n, std::uint64_t seed) {
  SiteOptions o;
  o.sites = n;
  o.seed = seed;
  return generate_sites(make_torus3(), o);
}

TEST(Sites, ReproducibleBitForBitForASeed) {
  const SiteSet a = torus_sites(3000, test::seed()), b = torus_sites(3000, test::seed());
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(0, std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(a.points[0])));
  EXPECT_EQ(a.boundary_triangles, b.boundary_triangles);
  const SiteSet c = torus_sites(3000, test::seed() + 1);
  EXPECT_NE(0, std::memcmp(a.points.data(), c.points.data(), std::min(a.points.size(), c.points.size()) * sizeof(a.points[0])));
}

TEST(Sites, CountAndKinds) {
  const SiteSet s = torus_sites(5000, test::seed());
  EXPECT_EQ(static_cast<std::int64_t>(s.points.size()), 5000);
  EXPECT_EQ(s.corners, 8);
  EXPECT_GT(s.on_edges, 0);
  EXPECT_EQ(s.on_edges % 12, 0);   // the same parameters on the four edges of each class
  EXPECT_EQ(s.on_facets % 2, 0);   // every facet site has its twin
  EXPECT_EQ(s.corners + s.on_edges + s.on_facets + s.interior, 5000);
  // Every corner of the cube is a site.
  for (double x : {0.0, 2 * M_PI})
    for (double y : {0.0, 2 * M_PI})
      for (double z : {0.0, 2 * M_PI}) {
        bool found = false;
        for (const auto& p : s.points) found |= p == glm::dvec3(x, y, z);
        EXPECT_TRUE(found);
      }
}

// Identified facets carry congruent triangulations: each boundary triangle's partner is its
// translate by 2 pi along one axis, corner by corner, and the corners are one vertex class.
TEST(Sites, BoundaryTrianglesMatchedAcrossIdentifiedFacets) {
  const SiteSet s = torus_sites(4000, test::seed());
  ASSERT_EQ(s.partner.size(), s.boundary_triangles.size());
  const double period = 2 * M_PI;
  for (std::size_t k = 0; k < s.boundary_triangles.size(); ++k) {
    const std::int32_t j = s.partner[k];
    ASSERT_GE(j, 0);
    ASSERT_EQ(static_cast<std::size_t>(s.partner[j]), k);
    const glm::dvec3 shift = s.points[s.boundary_triangles[j][0]] - s.points[s.boundary_triangles[k][0]];
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (std::abs(std::abs(shift[a]) - period) < 1e-12) axis = a;
    ASSERT_GE(axis, 0) << "triangle " << k;
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3 d = s.points[s.boundary_triangles[j][i]] - s.points[s.boundary_triangles[k][i]];
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(d[a], a == axis ? shift[a] : 0.0, 1e-12);
      EXPECT_EQ(s.point_class[s.boundary_triangles[j][i]], s.point_class[s.boundary_triangles[k][i]]);
    }
  }
}

// A graph immersion (x, y, z, F) with a sharp bump near one corner: curvature there is far
// above the flat remainder, so sites must crowd there, while the floor still feeds the rest.
class Bump final : public Immersion {
 public:
  glm::dvec4 eval(const glm::dvec3& p) const override {
    const glm::dvec3 d = p - glm::dvec3(0.2, 0.5, 0.5);
    return {p.x, p.y, p.z, 0.05 * std::exp(-glm::dot(d, d) / 0.01)};
  }
};

TEST(Sites, DenserWhereCurvatureIsLarger) {
  Model m;
  m.name = "bump";
  m.domain = plain_cube(0.0, 1.0);
  m.phi = std::make_unique<Bump>();
  SiteOptions o;
  o.sites = 20000;
  o.seed = test::seed();
  o.lattice = 20;
  const SiteSet s = generate_sites(m, o);
  std::int64_t near = 0, far = 0;
  for (const auto& p : s.points) {
    if (p.x < 0.4) ++near;
    else if (p.x > 0.6) ++far;
  }
  EXPECT_GT(double(near), 2.0 * double(far));
  EXPECT_GT(far, 1000);  // the floor: flat regions still get sites
  // Unidentified facets: boundary triangles without partners.
  for (std::int32_t p : s.partner) EXPECT_EQ(p, -1);
}

TEST(Sites, RefusesTooFewSites) {
  SiteOptions o;
  o.sites = 3;
  EXPECT_THROW(generate_sites(make_torus3(), o), std::invalid_argument);
}

TEST(Sites, TheMeshKeepsEveryBoundaryTriangleOfPAndGluesThem) {
  // mesh_model throws if TetGen drops or splits a boundary triangle; the result is closed.
  MeshReport r;
  SiteOptions o;
  o.seams = Seams::Constrained;
  o.sites = 1500;
  o.seed = test::seed();
  const TetComplex c = mesh_model(make_torus3(), o, &r);
  EXPECT_EQ(r.steiner_points, 0);
  EXPECT_GT(r.boundary_triangles, 0);
  EXPECT_TRUE(r.topology.closed);
  EXPECT_EQ(r.topology.euler, 0);
}

}  // namespace
}  // namespace hs

namespace hs {
namespace {

// A stage that says nothing while it runs (TetGen) gets a line a second with its estimate;
// each line begins with '\r' (a terminal redraws it in place), and none comes after the stage.
TEST(Progress, TickerReportsElapsedAndEstimateUntilTheStageEnds) {
  std::vector<std::string> lines;
  std::mutex m;
  {
    ProgressTicker ticker(
        [&](const std::string& line) {
          std::lock_guard<std::mutex> lock(m);
          lines.push_back(line);
        },
        "tetgen", 7.0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1300));
  }
  const std::size_t seen = lines.size();
  ASSERT_GE(seen, 1u);
  EXPECT_EQ(lines[0], "\rtetgen: 1 s of about 7 s");
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  EXPECT_EQ(lines.size(), seen);  // stopped with the stage
  ProgressTicker silent({}, "tetgen", 1.0);  // no callback: no thread, nothing printed
}

}  // namespace
}  // namespace hs
