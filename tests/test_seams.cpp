// The seam construction (docs/DESIGN.md, "The seams"): the motions of a box with identified
// faces, the Delaunay property across the faces checked against every copy of every site, the
// sizing by the image, and the refusals of a mesh too coarse for the gluing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "complex/quality.h"
#include "meshing/box_motions.h"
#include "meshing/box_sites.h"
#include "meshing/description.h"
#include "meshing/mesher.h"
#include "meshing/rng.h"
#include "meshing/seam_delaunay.h"
#include "test_support.h"

namespace hs {
namespace {

BoxFaces box_with(FaceRule::Kind k0, FaceRule::Kind k1, FaceRule::Kind k2, int flip0 = -1) {
  BoxFaces b;
  b.lo = glm::dvec3(0.0, -1.0, 2.0);
  b.hi = glm::dvec3(2.0, 1.5, 3.0);
  b.rules[0].kind = k0;
  b.rules[0].flip_axis = flip0;
  b.rules[1].kind = k1;
  b.rules[2].kind = k2;
  return b;
}

// The copy of P a point lies in, per axis: floor((p - lo) / extent).
glm::ivec3 tile_of(const BoxFaces& b, const glm::dvec3& p) {
  return glm::ivec3(glm::floor((p - b.lo) / (b.hi - b.lo)));
}

TEST(Seams, TheMotionsReachEveryNeighbouringCopyOnce) {
  for (const BoxFaces& b : {box_with(FaceRule::Periodic, FaceRule::Periodic, FaceRule::Periodic),
                            box_with(FaceRule::Flip, FaceRule::Periodic, FaceRule::Periodic, 1),
                            box_with(FaceRule::Flip, FaceRule::Periodic, FaceRule::Free, 2),
                            box_with(FaceRule::Periodic, FaceRule::Free, FaceRule::Free)}) {
    const std::vector<Motion> m = neighbour_motions(b);
    int identified = 0;
    for (int a = 0; a < 3; ++a) identified += b.identified(a);
    ASSERT_EQ(m.size(), std::size_t(std::pow(3, identified)) - 1);
    const glm::dvec3 centre = 0.5 * (b.lo + b.hi) + glm::dvec3(0.01, 0.02, 0.03);  // off every mirror
    std::set<std::tuple<int, int, int>> tiles;
    for (const Motion& g : m) {
      const glm::dvec3 q = g.apply(b, centre);
      const glm::ivec3 t = tile_of(b, q);
      for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(t[a]), b.identified(a) ? 1 : 0);
      tiles.insert({t.x, t.y, t.z});
      // Back through the faces: the same point of P, by the inverse motion.
      Motion back;
      const glm::dvec3 r = wrap_into(b, q, &back);
      EXPECT_LT(glm::length(r - centre), 1e-12);
      EXPECT_TRUE(back == g.inverse());
      EXPECT_TRUE(g.then(g.inverse()).identity());
    }
    EXPECT_EQ(tiles.size(), m.size());
    EXPECT_EQ(tiles.count({0, 0, 0}), 0u);
  }
}

// Every kept tetrahedron's circumsphere, in the Delaunay metric, holds no site and no copy of
// one strictly inside: the triangulation of the manifold is Delaunay at the seams as in the
// interior. Checked against every copy in the 27 copies of P, through a grid.
double share_not_delaunay(const BoxFaces& box, const std::vector<glm::dvec3>& sites, const std::vector<std::int32_t>& tets,
                          const std::function<glm::dvec3(std::int64_t, int)>& corner, const glm::dvec3& scale) {
  std::vector<glm::dvec3> all;
  for (const auto& p : sites) all.push_back(p * scale);
  for (const Motion& g : neighbour_motions(box))
    for (const auto& p : sites) all.push_back(g.apply(box, p) * scale);
  const glm::dvec3 lo = (box.lo - (box.hi - box.lo)) * scale, size = 3.0 * (box.hi - box.lo) * scale;
  const int n = 48;
  std::unordered_map<std::int64_t, std::vector<std::int32_t>> grid;
  auto cell = [&](const glm::dvec3& p, int a) { return std::clamp(int((p[a] - lo[a]) / size[a] * n), 0, n - 1); };
  for (std::size_t i = 0; i < all.size(); ++i)
    grid[(std::int64_t(cell(all[i], 2)) * n + cell(all[i], 1)) * n + cell(all[i], 0)].push_back(std::int32_t(i));
  std::int64_t bad = 0;
  const std::int64_t T = std::int64_t(tets.size() / 4);
  for (std::int64_t t = 0; t < T; ++t) {
    glm::dvec3 x[4];
    for (int i = 0; i < 4; ++i) x[i] = corner(t, i) * scale;
    const glm::dvec3 u = x[1] - x[0], v = x[2] - x[0], w = x[3] - x[0];
    const glm::dvec3 c = x[0] + (glm::dot(u, u) * glm::cross(v, w) + glm::dot(v, v) * glm::cross(w, u) +
                                 glm::dot(w, w) * glm::cross(u, v)) /
                                    (2.0 * glm::dot(u, glm::cross(v, w)));
    const double r2 = glm::dot(x[0] - c, x[0] - c), r = std::sqrt(r2);
    bool inside = false;
    for (int k = cell(c - r, 2); k <= cell(c + r, 2) && !inside; ++k)
      for (int j = cell(c - r, 1); j <= cell(c + r, 1) && !inside; ++j)
        for (int i = cell(c - r, 0); i <= cell(c + r, 0) && !inside; ++i) {
          auto it = grid.find((std::int64_t(k) * n + j) * n + i);
          if (it == grid.end()) continue;
          for (std::int32_t q : it->second) inside |= glm::dot(all[q] - c, all[q] - c) < r2 * (1.0 - 1e-9);
        }
    bad += inside;
  }
  return double(bad) / double(T);
}

TEST(Seams, EveryCircumsphereIsEmptyOfEveryCopyOfEverySite) {
  struct Case {
    std::string name;
    Model model;
    std::int64_t sites;
  };
  std::vector<Case> cases;
  cases.push_back({"torus3", make_torus3(), 6500});
  cases.push_back({"klein3", make_klein3(), 3000});
  cases.push_back({"thick_torus", load_model_description(shipped_models_folder() + "/thick_torus.toml"), 3000});
  for (const Case& k : cases) {
    SiteOptions o;
    o.sites = k.sites;
    o.seed = test::seed();
    BoxSiteSet s = generate_box_sites(k.model, o);
    const BoxFaces& box = *k.model.domain.box;
    relax_box_sites(box, s, 2);
    SeamOptions so;
    so.scale = s.sizing.scale;
    const SeamTriangulation t = delaunay_across_seams(box, s.points, so);
    const double share = share_not_delaunay(
        box, s.points, t.tets, [&](std::int64_t tet, int i) { return t.corner(box, s.points, tet, i); }, so.scale);
    EXPECT_EQ(share, 0.0) << k.name;
    // Each class once: as many tetrahedra as a closed 3-manifold's Euler count allows, P's volume.
    double volume = 0.0;
    for (std::int64_t tet = 0; tet < std::int64_t(t.tets.size() / 4); ++tet) {
      const glm::dvec3 a = t.corner(box, s.points, tet, 0), b = t.corner(box, s.points, tet, 1),
                       c = t.corner(box, s.points, tet, 2), d = t.corner(box, s.points, tet, 3);
      const double v = glm::dot(b - a, glm::cross(c - a, d - a)) / 6.0;
      ASSERT_GT(v, 0.0) << k.name << ": tetrahedron " << tet << " is not positive in P";
      volume += v;
    }
    const glm::dvec3 e = box.hi - box.lo;
    EXPECT_NEAR(volume, e.x * e.y * e.z, 1e-9 * e.x * e.y * e.z) << k.name;
  }
}

// The faces constrained, then glued (the method before the seams): near the faces the
// triangulation is not Delaunay for the copies across them; the seams are what fix it.
TEST(Seams, TheConstrainedFacesAreNotDelaunayAcrossThem) {
  SiteOptions o;
  o.sites = 6500;
  o.seed = test::seed();
  o.seams = Seams::Constrained;
  o.density = SiteDensity::Paper;
  const Model m = make_torus3();
  const TetComplex c = mesh_model(m, o);
  const BoxFaces& box = *m.domain.box;
  std::vector<glm::dvec3> sites(c.param.begin(), c.param.end());
  // Corners unwrapped next to the tetrahedron's first (torus3: translations only, small tets).
  auto corner = [&](std::int64_t t, int i) {
    const glm::dvec3 p0 = sites[c.tet_vertices[4 * t]];
    glm::dvec3 p = sites[c.tet_vertices[4 * t + i]];
    for (int a = 0; a < 3; ++a) p[a] -= 2 * M_PI * std::round((p[a] - p0[a]) / (2 * M_PI));
    return p;
  };
  const double share = share_not_delaunay(box, sites, c.tet_vertices, corner, glm::dvec3(1.0));
  RecordProperty("share_not_delaunay", std::to_string(share));
  EXPECT_GT(share, 0.02);
}

// The Delaunay metric and the sizing: phi's average stretch per axis (torus3: 1, about 2.12, about
// 4.27, from the lengths 1, b + cos theta, a + cos psi (b + cos theta)), and more sites per unit
// of P where the curvature in that metric is larger.
TEST(Seams, TheSizingFollowsTheCurvatureInTheImagesMetric) {
  SiteOptions o;
  o.lattice = 24;
  const Sizing s = size_sites(make_torus3(), o);
  EXPECT_NEAR(s.scale.x, 1.0, 1e-9);
  EXPECT_NEAR(s.scale.y, std::sqrt(4.5), 0.01);   // mean of (2 + cos theta)^2 = 4.5
  EXPECT_NEAR(s.scale.z, std::sqrt(18.25), 0.05);  // mean of (4 + cos psi (2 + cos theta))^2
  o.density = SiteDensity::Paper;
  EXPECT_EQ(size_sites(make_torus3(), o).scale, glm::dvec3(1.0));
  // The graph of a flat function has h = 0: the floor makes the density uniform.
  Model flat = make_graph3();
  o.density = SiteDensity::Image;
  class Plane final : public Immersion {
   public:
    glm::dvec4 eval(const glm::dvec3& p) const override { return {p.x, p.y, p.z, 0.5 * p.x + 0.25 * p.y}; }
  };
  flat.phi = std::make_unique<Plane>();
  const Sizing f = size_sites(flat, o);
  const auto [lo, hi] = std::minmax_element(f.field.sample.begin(), f.field.sample.end());
  EXPECT_NEAR(*lo, *hi, 1e-6 * *hi);
}

TEST(Seams, TooFewSitesForTheSeamsAreRefusedWithACount) {
  SiteOptions o;
  o.sites = 60;
  try {
    mesh_model(make_torus3(), o);
    FAIL() << "60 sites meshed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("too few for this box"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("245"), std::string::npos) << e.what();
  }
  // Above the count: either a complex that validates, or the refusal that names --sites.
  for (std::int64_t n : {250, 300, 400}) {
    o.sites = n;
    try {
      MeshReport r;
      const TetComplex c = mesh_model(make_torus3(), o, &r);
      EXPECT_EQ(r.topology.euler, 0) << n;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("too coarse"), std::string::npos) << n << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("--sites"), std::string::npos) << n << ": " << e.what();
    }
  }
}

// The paper-size 3-torus: its tetrahedra in shape in R^4, its edges near phi(P) (the
// self-check finds it embedded: SelfCheck.TheThreeTorusIsEmbeddedOnceTheMeshResolvesIt).
TEST(Seams, ThePaperSizeTorusIsEmbeddedShapelyAndNearItsImage) {
  MeshReport r;
  SiteOptions o;
  o.seed = test::seed();
  const TetComplex c = mesh_model(make_torus3(), o, &r);
  EXPECT_LE(c.num_tets(), 45000);
  EXPECT_EQ(r.seams, "delaunay");
  EXPECT_EQ(r.relaxed, 4);
  EXPECT_GT(r.seam_copies, 0);
  EXPECT_GT(r.chord_error, 0.0);
  EXPECT_LT(r.chord_error, 0.3);
  // In R^4 (seeds 1, 2, 3: 0.14 %, 0.31 %, 0.26 % under 10 degrees, none under 4; the
  // constrained faces and the paper's density: about 20 %, the smallest 0.06 to 0.17 degrees).
  const MeshQuality q = measure_quality(c);
  EXPECT_LE(q.below_10, 0.01);
  EXPECT_LE(q.below_5, 0.002);
  EXPECT_GE(q.min_dihedral, 3.0);
  EXPECT_LE(q.radius_edge_p99, 3.0);
  EXPECT_LE(q.edge_max / q.edge_min, 20.0);
}

}  // namespace
}  // namespace hs
