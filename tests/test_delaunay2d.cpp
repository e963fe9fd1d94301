// The polygon triangulator used for identified facets.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include <glm/geometric.hpp>

#include "meshing/delaunay2d.h"
#include "meshing/rng.h"
#include "test_support.h"

namespace hs {
namespace {

double area(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

struct Square {
  std::vector<glm::dvec2> pts;
  std::vector<int> corners;
  std::vector<std::vector<int>> sides;
  std::vector<int> interior;
};

Square random_square(int per_side, int inside, std::uint64_t seed) {
  Rng rng(seed);
  Square s;
  const glm::dvec2 c[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int k = 0; k < 4; ++k) {
    s.corners.push_back(int(s.pts.size()));
    s.pts.push_back(c[k]);
  }
  s.sides.resize(4);
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < per_side; ++j) {
      const double t = (j + 0.5 + 0.4 * (rng.uniform() - 0.5)) / per_side;
      s.sides[k].push_back(int(s.pts.size()));
      s.pts.push_back(c[k] + (c[(k + 1) % 4] - c[k]) * t);
    }
  }
  for (int j = 0; j < inside; ++j) {
    s.interior.push_back(int(s.pts.size()));
    s.pts.push_back({rng.uniform(), rng.uniform()});
  }
  return s;
}

TEST(Delaunay2d, TriangulatesTheSquareExactlyAndDelaunay) {
  for (int trial = 0; trial < 5; ++trial) {
    const Square s = random_square(3 + trial, 40 + 30 * trial, test::seed() + trial);
    const PolygonTriangulation t = triangulate_convex_polygon(s.pts, s.corners, s.sides, s.interior);
    ASSERT_TRUE(t.dropped.empty());
    const int n = int(s.pts.size()), h = 4 + 4 * (3 + trial);
    EXPECT_EQ(int(t.triangles.size()), 2 * n - h - 2);  // Euler for a triangulated polygon
    double total = 0.0;
    std::map<std::pair<int, int>, int> edges;
    std::set<int> used;
    for (const auto& tri : t.triangles) {
      const double a = area(s.pts[tri[0]], s.pts[tri[1]], s.pts[tri[2]]);
      EXPECT_GT(a, 0.0);  // counter-clockwise, not degenerate
      total += a;
      for (int i = 0; i < 3; ++i) {
        ++edges[{std::min(tri[i], tri[(i + 1) % 3]), std::max(tri[i], tri[(i + 1) % 3])}];
        used.insert(tri[i]);
      }
      // Empty circumcircle against every point.
      const glm::dvec2 a0 = s.pts[tri[0]], b0 = s.pts[tri[1]], c0 = s.pts[tri[2]];
      const double d = 2 * (a0.x * (b0.y - c0.y) + b0.x * (c0.y - a0.y) + c0.x * (a0.y - b0.y));
      const glm::dvec2 centre(
          (glm::dot(a0, a0) * (b0.y - c0.y) + glm::dot(b0, b0) * (c0.y - a0.y) + glm::dot(c0, c0) * (a0.y - b0.y)) / d,
          (glm::dot(a0, a0) * (c0.x - b0.x) + glm::dot(b0, b0) * (a0.x - c0.x) + glm::dot(c0, c0) * (b0.x - a0.x)) / d);
      const double r2 = glm::dot(a0 - centre, a0 - centre);
      for (const auto& p : s.pts) EXPECT_GE(glm::dot(p - centre, p - centre), r2 * (1 - 1e-9));
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_EQ(int(used.size()), n);
    int boundary = 0;
    for (const auto& [e, count] : edges) {
      EXPECT_LE(count, 2);
      boundary += count == 1;
    }
    EXPECT_EQ(boundary, h);
  }
}

TEST(Delaunay2d, PointOutsideIsAnError) {
  Square s = random_square(2, 5, test::seed());
  s.interior.push_back(int(s.pts.size()));
  s.pts.push_back({1.5, 0.5});
  EXPECT_THROW(triangulate_convex_polygon(s.pts, s.corners, s.sides, s.interior), std::runtime_error);
}

}  // namespace
}  // namespace hs
