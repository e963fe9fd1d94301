// The seams' Delaunay step (meshing/delaunay3d.h): CGAL and TetGen, two exact implementations,
// find the same tetrahedra of points in general position; the order is canonical and does not
// depend on the thread count; and what cannot be tetrahedralized is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>

#include "meshing/delaunay3d.h"
#include "meshing/rng.h"
#include "meshing/seam_delaunay.h"
#include "test_support.h"

namespace hs {
namespace {

std::vector<glm::dvec3> random_points(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<glm::dvec3> p(n);
  for (auto& x : p) x = glm::dvec3(rng.uniform(0, 3), rng.uniform(-1, 1), rng.uniform(0, 0.5));
  return p;
}

std::vector<Quad> quads(const TetQuads& t) { return std::vector<Quad>(t.data(), t.data() + t.size()); }

// 3,000 points take CGAL's one-thread path, 40,000 its parallel one.
TEST(Delaunay3d, CgalAndTetGenFindTheSameTetrahedra) {
  if (default_triangulator() != Triangulator::kCgal) GTEST_SKIP() << "built without CGAL";
  for (const std::size_t n : {3000u, 40000u}) {
    const auto points = random_points(n, test::seed() + n);
    const std::vector<Quad> cgal = quads(delaunay_tetrahedra(points, Triangulator::kCgal, 2));
    const std::vector<Quad> tetgen = quads(delaunay_tetrahedra(points, Triangulator::kTetGen, 1));
    ASSERT_GT(cgal.size(), 5 * n) << n;  // about 6.5 tetrahedra per point in a box
    EXPECT_EQ(cgal, tetgen) << n << " points";
  }
}

TEST(Delaunay3d, TheOrderIsCanonicalWhateverTheThreads) {
  const auto points = random_points(30000, test::seed());
  const std::vector<Quad> one = quads(delaunay_tetrahedra(points, default_triangulator(), 1));
  for (std::size_t t = 0; t < one.size(); ++t) {
    ASSERT_TRUE(std::is_sorted(one[t].begin(), one[t].end())) << t;
    ASSERT_TRUE(std::adjacent_find(one[t].begin(), one[t].end()) == one[t].end()) << t;
    if (t) {
      ASSERT_LT(one[t - 1], one[t]) << t;
    }
  }
  for (unsigned threads : {2u, 3u}) EXPECT_EQ(quads(delaunay_tetrahedra(points, default_triangulator(), threads)), one);
  // The volume is the hull's: the points fill the box but for a thin skin.
  double volume = 0.0;
  for (const Quad& q : one) {
    const glm::dvec3 a = points[q[0]], b = points[q[1]], c = points[q[2]], d = points[q[3]];
    volume += std::abs(glm::dot(b - a, glm::cross(c - a, d - a))) / 6.0;
  }
  EXPECT_GT(volume, 0.97 * 3.0);
  EXPECT_LE(volume, 3.0 * (1 + 1e-12));
}

TEST(Delaunay3d, RefusesWhatHasNoTetrahedra) {
  for (const Triangulator with : {default_triangulator(), Triangulator::kTetGen}) {
    EXPECT_THROW(delaunay_tetrahedra({glm::dvec3(0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)}, with, 1),
                 std::invalid_argument);
    std::vector<glm::dvec3> flat;
    for (int i = 0; i < 50; ++i) flat.emplace_back(i % 7, i / 7, 0.0);
    EXPECT_THROW(delaunay_tetrahedra(flat, with, 2), std::runtime_error) << triangulator_name(with);
    for (auto& p : flat) p = glm::dvec3(p.x, p.y, 0.3 * p.x - 0.7 * p.y);  // a plane across the axes
    EXPECT_THROW(delaunay_tetrahedra(flat, with, 2), std::runtime_error) << triangulator_name(with);
  }
  EXPECT_THROW(parse_triangulator("qhull"), std::invalid_argument);
  EXPECT_EQ(parse_triangulator("tetgen"), Triangulator::kTetGen);
}

// The seam triangulation and the Voronoi centroids a Lloyd iteration moves the sites to: the
// same bits on one thread as on two, with either library.
TEST(Delaunay3d, TheSeamsAndTheirCentroidsDoNotDependOnTheThreads) {
  BoxFaces box;
  box.lo = glm::dvec3(0.0);
  box.hi = glm::dvec3(2.0, 3.0, 4.0);
  const auto sites = [&] {
    Rng rng(test::seed() + 11);
    std::vector<glm::dvec3> p(25000);
    for (auto& x : p) x = glm::dvec3(rng.uniform(0, 2), rng.uniform(0, 3), rng.uniform(0, 4));
    return p;
  }();
  SeamOptions o;
  o.centroid_weight = [](const glm::dvec3& p) { return 1.0 + p.x * p.y; };
  o.threads = 1;
  const SeamTriangulation one = delaunay_across_seams(box, sites, o);
  o.threads = 2;
  const SeamTriangulation two = delaunay_across_seams(box, sites, o);
  EXPECT_EQ(one.tets, two.tets);
  EXPECT_EQ(one.corner_motion, two.corner_motion);
  ASSERT_EQ(one.centroids.size(), sites.size());
  EXPECT_TRUE(one.centroids == two.centroids);
  if (default_triangulator() == Triangulator::kCgal) {
    o.triangulator = Triangulator::kTetGen;
    EXPECT_EQ(delaunay_across_seams(box, sites, o).tets, one.tets) << "TetGen's seams";
  }
}

}  // namespace
}  // namespace hs
