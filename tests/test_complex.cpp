// Properties of every complex the project builds: tnext, closedness, orientation, Euler
// characteristic, vertex 4-normals, locality order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <string>

#include <glm/geometric.hpp>

#include "common/tnext.h"
#include "common/slice.h"
#include "test_support.h"
#include "complex/cell_tuple.h"
#include "complex/gluing.h"
#include "complex/normals.h"
#include "complex/device_form.h"
#include "complex/validate.h"
#include "complex/quality.h"
#include "engine/resident.h"

namespace hs {
namespace {

using Case = test::ZooCase;
std::vector<Case> cases() { return test::zoo(); }


class EveryComplex : public ::testing::TestWithParam<Case> {};

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  return (std::uint64_t(std::uint32_t(std::min(a, b))) << 32) | std::uint32_t(std::max(a, b));
}

// The topology the model has: a manifold, closed or bounded, orientable (and then oriented,
// as the mesher orients every tetrahedron) or not, with its Euler characteristic.
TEST_P(EveryComplex, IsAManifoldWithTheTopologyOfItsModel) {
  const Case& want = GetParam();
  const TetComplex& c = want.get();
  const Validation v = validate(c);
  ASSERT_TRUE(v.ok) << v.error;
  EXPECT_TRUE(v.topology.manifold);
  EXPECT_EQ(v.topology.closed, want.closed);
  EXPECT_EQ(v.topology.orientable, want.orientable);
  EXPECT_EQ(v.topology.oriented, want.orientable);
  EXPECT_EQ(v.topology.euler, want.euler);
  EXPECT_EQ(v.topology.boundary_facets == 0, want.closed);
  EXPECT_EQ(2 * v.topology.facets, 4 * c.num_tets() + v.topology.boundary_facets);
}

// For every edge: the tnext walk closes after deg(e) steps (deg counted by brute force over
// the tetrahedra's vertex pairs), visits only tetrahedra containing the edge, and the degrees
// sum to 6T. Round an edge on the boundary the walk is a path: it reaches the boundary within
// deg(e) steps, and there only (a bounded complex's interior edges close as the others do).
TEST_P(EveryComplex, TnextWalksCloseAfterTheEdgeDegree) {
  const TetComplex& c = GetParam().get();
  const std::int64_t T = c.num_tets();
  std::map<std::uint64_t, int> degree;
  for (std::int64_t t = 0; t < T; ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) ++degree[edge_key(c.vertex(t, i), c.vertex(t, j))];
  std::int64_t sum = 0;
  for (const auto& [e, d] : degree) sum += d;
  EXPECT_EQ(sum, 6 * T);
  for (std::int64_t t = 0; t < T; ++t)
    for (int e = 0; e < 6; ++e) {
      const CellTuple start{static_cast<std::int32_t>(t), edge_tuple_labels(e)};
      const std::int32_t a = c.vertex(t, start.labels[0]), b = c.vertex(t, start.labels[1]);
      const int deg = degree.at(edge_key(a, b));
      CellTuple x = start;
      for (int step = 1; step <= deg; ++step) {
        x = tnext(c, x);
        if (x.tet < 0) {
          ASSERT_FALSE(GetParam().closed) << "tet " << t << " edge " << e << ": a boundary in a closed complex";
          x = start;  // a path: it ended at the boundary
          break;
        }
        ASSERT_EQ(c.vertex(x.tet, x.labels[0]), a) << "tet " << t << " edge " << e << " step " << step;
        ASSERT_EQ(c.vertex(x.tet, x.labels[1]), b);
        if (step < deg) {
          ASSERT_FALSE(x == start) << "closed early at step " << step << " of " << deg;
        }
      }
      ASSERT_TRUE(x == start) << "tet " << t << " edge " << e << " did not close after " << deg;
    }
}

// The paper's Figure 5 (no swap of the last two labels) steps back across the same facet.
TEST_P(EveryComplex, PaperTnextWithoutTheSwapReturnsAfterTwoSteps) {
  const TetComplex& c = GetParam().get();
  auto paper_tnext = [&](CellTuple a) {
    const Perm s = c.gluing(a.tet, a.labels[3]);
    return CellTuple{c.neighbour(a.tet, a.labels[3]),
                     Perm(s[a.labels[0]], s[a.labels[1]], s[a.labels[2]], s[a.labels[3]])};
  };
  int interior = 0;
  for (std::int64_t t = 0; t < std::min<std::int64_t>(c.num_tets(), 500); ++t) {
    const CellTuple a{static_cast<std::int32_t>(t), Perm()};
    if (c.neighbour(a.tet, a.labels[3]) < 0) continue;  // facet p0p1p2 on the boundary: no step
    ++interior;
    EXPECT_TRUE(paper_tnext(paper_tnext(a)) == a);
    const CellTuple x = tnext(c, a);
    if (x.tet >= 0) {
      EXPECT_FALSE(tnext(c, x) == a);  // every interior edge has degree >= 3
    }
  }
  EXPECT_GT(interior, 0);
}

// The device form (packed gluing words) walks exactly like the host form, for all 24
// labellings of every tetrahedron.
TEST_P(EveryComplex, PackedGluingsWalkLikeAdjAndPmt) {
  const TetComplex& c = GetParam().get();
  const std::vector<std::uint32_t> glue = pack_gluings(c);
  for (std::int64_t t = 0; t < c.num_tets(); ++t)
    for (Perm p : Perm::all()) {
      const hs_cell_tuple a{static_cast<hs_int>(t), p.code()};
      const hs_cell_tuple packed = hs_tnext_glued(a, glue.data());
      const CellTuple host = tnext(c, CellTuple{a.tet, p});
      ASSERT_EQ(packed.tet, host.tet);
      if (host.tet >= 0) {
        ASSERT_EQ(packed.perm, host.labels.code());  // no labels across the boundary
      }
    }
}

TEST_P(EveryComplex, VertexNormalsAreUnitAndDeviceBytesWithinBudget) {
  const TetComplex& c = GetParam().get();
  ASSERT_EQ(c.normal4.size(), c.position.size());
  for (const auto& n : c.normal4) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
  if (c.num_tets() >= 1000) {
    // The resident arrays the slicing keeps (host/engine/resident.h), against the model that
    // info and bench report: within 5 % (the model counts the ring bounds as one per
    // tetrahedron; an edge has five or six tetrahedra around it, a tetrahedron six edges).
    const ResidentComplex r = make_resident(c, HS_SCAN_BLOCK);
    const double bytes = 16.0 * (r.tets.size() + r.position.size() + r.vertex_normal4.size() + r.sub_box.size()) +
                         4.0 * r.glue.size() + 1.0 * r.owner_mask.size();
    EXPECT_NEAR(device_bytes_per_tet(c), bytes / double(c.num_tets()), 0.01 * device_bytes_per_tet(c));
    // 34 bytes per tetrahedron and 32 per vertex: under 40 per tetrahedron wherever a vertex
    // has six or more tetrahedra (a Delaunay mesh of a closed 3-manifold: about 6.5).
    EXPECT_LE(device_bytes_per_tet(c) - 32.0 * double(c.num_vertices()) / double(c.num_tets()), 34.01);
    if (6 * c.num_vertices() <= c.num_tets()) {
      EXPECT_LE(device_bytes_per_tet(c), 40.0);
    }
  }
}

// The owner masks: every edge (its two vertex ids) has exactly one owner, the first
// tetrahedron in tetrahedron order that holds it; the validation finds the same from its rings,
// and refuses a complex whose masks say otherwise.
TEST_P(EveryComplex, OwnerMasksNameEachEdgesFirstTetrahedron) {
  TetComplex c = GetParam().get();
  const std::int64_t T = c.num_tets();
  const std::vector<std::uint8_t> owner = edge_owner_masks(T, pack_gluings(c).data());
  std::map<std::uint64_t, std::pair<std::int64_t, int>> first;  // edge -> (first tetrahedron, owners)
  for (std::int64_t t = 0; t < T; ++t)
    for (int e = 0; e < 6; ++e) {
      const std::uint64_t key = edge_key(c.vertex(t, HS_EDGE_END[e][0]), c.vertex(t, HS_EDGE_END[e][1]));
      auto it = first.emplace(key, std::make_pair(t, 0)).first;
      if (owner[t] & (1u << e)) {
        ++it->second.second;
        EXPECT_EQ(it->second.first, t) << "edge of tetrahedron " << t << ", local " << e;
      }
    }
  for (const auto& [key, f] : first) ASSERT_EQ(f.second, 1) << "edge " << key;
  c.owner_mask = owner;
  EXPECT_TRUE(validate(c).ok) << validate(c).error;
  const std::int64_t t = T / 2;
  c.owner_mask[t] ^= 1u;
  const Validation v = validate(c);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.tet, t);
  EXPECT_NE(v.error.find("owner mask"), std::string::npos) << v.error;
}

TEST_P(EveryComplex, TetrahedraAreSortedByTheirSmallestVertex) {
  const TetComplex& c = GetParam().get();
  std::int32_t prev = -1;
  for (std::int64_t t = 0; t < c.num_tets(); ++t) {
    std::int32_t m = std::min(std::min(c.vertex(t, 0), c.vertex(t, 1)), std::min(c.vertex(t, 2), c.vertex(t, 3)));
    ASSERT_GE(m, prev);
    prev = m;
  }
}

// The floor the meshes hold today: no degenerate tetrahedron, and the shares of thin ones no
// worse than the mesher gives now with some room for other seeds (torus3 at the paper's size:
// 19.8 % of tetrahedra below 10 degrees, 6.5 % below 5, radius-edge median 2.6; klein3 at 2,000
// sites the worst, 29.5 %, 11.5 %, 3.3; the 3-sphere's subdivided 16-cell none), so a change
// that makes them worse fails here.
TEST_P(EveryComplex, ShapeInR4HoldsTodaysFloor) {
  const TetComplex& c = GetParam().get();
  const MeshQuality q = measure_quality(c);
  EXPECT_GT(q.min_dihedral, 0.0);
  EXPECT_TRUE(std::isfinite(q.radius_edge_max));
  // Sized by the image, relaxed, Delaunay across the seams, slivers perturbed: the free faces'
  // sites (graph3, thick_torus) are Monte Carlo and leave the most (5 % under 10 degrees).
  EXPECT_LE(q.below_10, 0.08) << GetParam().name;
  EXPECT_LE(q.below_5, 0.03) << GetParam().name;
  EXPECT_LE(q.radius_edge_median, 1.5) << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(Complexes, EveryComplex, ::testing::ValuesIn(cases()),
                         [](const auto& test_info) { return test_info.param.name; });

TEST(Torus3, EveryTetrahedronIsPositiveInP) {
  const TetComplex& c = test::torus3(6500);
  ASSERT_TRUE(c.has_param());
  const double period = 2.0 * M_PI;
  for (std::int64_t t = 0; t < c.num_tets(); ++t) {
    glm::dvec3 p[4];
    for (int i = 0; i < 4; ++i) {
      p[i] = glm::dvec3(c.param[c.vertex(t, i)]);
      // Unwrap across the identified faces: the tetrahedron is small against the period.
      for (int k = 0; k < 3 && i > 0; ++k) p[i][k] -= period * std::round((p[i][k] - p[0][k]) / period);
    }
    const double det = glm::dot(p[1] - p[0], glm::cross(p[2] - p[0], p[3] - p[0]));
    ASSERT_GT(det, 0.0) << "tetrahedron " << t;
  }
}

TEST(Torus3, VertexPositionsAreOnTheImmersionAndNormalsFollowIt) {
  const TetComplex& c = test::torus3(2000);
  const Model m = make_torus3();
  std::int64_t close = 0, positive = 0, negative = 0;
  for (std::int64_t v = 0; v < c.num_vertices(); ++v) {
    const glm::dvec3 p(c.param[v]);
    const glm::dvec4 x = m.phi->eval(p);
    ASSERT_LT(glm::length(x - glm::dvec4(c.position[v])), 1e-5);
    // The exact unit normal of this immersion is the theta-circle's radial direction.
    const glm::dvec4 r(std::cos(p.z) * std::cos(p.y) * std::cos(p.x), std::sin(p.y) * std::cos(p.x),
                       std::sin(p.x), std::sin(p.z) * std::cos(p.y) * std::cos(p.x));
    const double d = glm::dot(r, glm::dvec4(c.normal4[v]));
    close += std::abs(d) > 0.9;
    positive += d > 0.3;
    negative += d < -0.3;
  }
  // The averaged normal follows the exact one: the mesh is isotropic in P while phi stretches
  // alpha by up to 7, so thin tetrahedra bend a few vertex normals, but the side is global.
  EXPECT_GT(double(close), 0.95 * double(c.num_vertices()));
  EXPECT_EQ(std::min(positive, negative), 0) << positive << " vs " << negative;
}

TEST(Sphere3, VerticesOnTheUnitSphereNormalsOutward) {
  for (int level = 0; level <= 3; ++level) {
    const TetComplex& c = test::sphere3(level);
    EXPECT_EQ(c.num_tets(), 16 * (1 << (3 * level)));
    for (std::int64_t v = 0; v < c.num_vertices(); ++v) {
      ASSERT_NEAR(glm::length(c.position[v]), 1.0f, 1e-6f);
      ASSERT_GT(glm::dot(c.normal4[v], c.position[v]), level == 0 ? 0.4f : 0.9f);
    }
  }
}

TEST(Sphere3, RefusesLevelsOutOfRange) {
  EXPECT_THROW(make_sphere3(-1), std::invalid_argument);
  EXPECT_THROW(make_sphere3(7), std::invalid_argument);
}

TEST(Torus3, ParametersOutsideTheImmersionRangeAreRefused) {
  EXPECT_THROW(make_torus3(3.0, 2.0), std::invalid_argument);  // a - 1 = b
  EXPECT_THROW(make_torus3(4.0, 1.0), std::invalid_argument);  // b = 1
  EXPECT_THROW(make_torus3(NAN, 2.0), std::invalid_argument);
  try {
    make_torus3(3.0, 2.5);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a - 1 must exceed b"), std::string::npos);
  }
  EXPECT_THROW(make_model("torus3", {{"c", 1.0}}), std::invalid_argument);
  EXPECT_THROW(make_model("klein", {}), std::invalid_argument);
}

TEST(Torus3, SameSeedSameComplexOtherSeedOther) {
  SiteOptions o;
  o.sites = 800;
  o.seed = test::seed();
  const TetComplex a = mesh_model(make_torus3(), o), b = mesh_model(make_torus3(), o);
  EXPECT_EQ(a.tet_vertices, b.tet_vertices);
  EXPECT_EQ(a.adj, b.adj);
  ASSERT_EQ(a.position.size(), b.position.size());
  EXPECT_EQ(0, std::memcmp(a.position.data(), b.position.data(), a.position.size() * sizeof(a.position[0])));
  o.seed += 1;
  const TetComplex d = mesh_model(make_torus3(), o);
  EXPECT_NE(a.tet_vertices, d.tet_vertices);
}

// Vertices along the Hilbert curve: consecutive vertices are close in R^4 compared with a
// random pair.
TEST(SpatialOrder, ConsecutiveVerticesAreNear) {
  const TetComplex& c = test::torus3(6500);
  double consecutive = 0.0, spread = 0.0, edge = 0.0;
  const std::int64_t V = c.num_vertices(), T = c.num_tets();
  for (std::int64_t v = 1; v < V; ++v) {
    consecutive += glm::length(c.position[v] - c.position[v - 1]);
    spread += glm::length(c.position[v] - c.position[(v * 7919) % V]);
  }
  for (std::int64_t t = 0; t < T; ++t) edge += glm::length(c.position[c.vertex(t, 0)] - c.position[c.vertex(t, 1)]);
  EXPECT_LT(consecutive, 0.25 * spread);
  EXPECT_LT(consecutive / double(V - 1), 2.5 * edge / double(T));
}


// The regular tetrahedron, turned into a general 3-space of R^4: every dihedral angle
// arccos(1/3) = 70.53 degrees and the radius-edge ratio sqrt(6)/4, the closed forms, whatever
// the turn and the scale.
TEST(Quality, TheRegularTetrahedronHasItsClosedFormsInAnyThreeSpaceOfR4) {
  const glm::dvec4 v[4] = {{1, 1, 1, 0}, {1, -1, -1, 0}, {-1, 1, -1, 0}, {-1, -1, 1, 0}};
  // A rotation in the xw plane and one in the yw plane, a scale and a shift.
  const auto turn = [](glm::dvec4 p) {
    const double a = 0.7, b = -1.3, k = 3.5;
    p = {std::cos(a) * p.x - std::sin(a) * p.w, p.y, p.z, std::sin(a) * p.x + std::cos(a) * p.w};
    p = {p.x, std::cos(b) * p.y - std::sin(b) * p.w, p.z, std::sin(b) * p.y + std::cos(b) * p.w};
    return k * p + glm::dvec4(2, -1, 0.5, 4);
  };
  const TetShape s = tet_shape(turn(v[0]), turn(v[1]), turn(v[2]), turn(v[3]));
  const double want = std::acos(1.0 / 3.0) * 180.0 / M_PI;
  EXPECT_NEAR(s.min_dihedral, want, 1e-9);
  EXPECT_NEAR(s.max_dihedral, want, 1e-9);
  EXPECT_NEAR(s.radius_edge, std::sqrt(6.0) / 4.0, 1e-12);
}

// A sliver: a square's corners lifted alternately by h out of its plane. Its dihedral angles
// tend to 0 (at the square's sides) and 180 degrees (at its diagonals) as h -> 0, while its
// radius-edge ratio stays near the square's sqrt(2)/2, as good as a tetrahedron's gets: the
// shape the radius-edge ratio cannot see and the dihedral angle can. Flattened (h = 0) it is
// degenerate: angle 0, ratio infinite.
TEST(Quality, ASliverHasASmallAngleAndItsFlatLimitIsDegenerate) {
  const auto sliver = [](double h) {
    return tet_shape({0, 0, h, 0}, {1, 0, -h, 0}, {1, 1, h, 0}, {0, 1, -h, 0});
  };
  const TetShape thin = sliver(0.01), fat = sliver(0.5);
  // At a diagonal the two other corners, the edge's direction taken out, are (1/2, -1/2, -2h)
  // and (-1/2, 1/2, -2h): cos = (4h^2 - 1/2) / (4h^2 + 1/2).
  const double h2 = 4.0 * 0.01 * 0.01;
  EXPECT_NEAR(thin.max_dihedral, std::acos((h2 - 0.5) / (h2 + 0.5)) * 180.0 / M_PI, 1e-9);
  EXPECT_LT(thin.min_dihedral, 3.0);
  EXPECT_GT(sliver(0.001).max_dihedral, thin.max_dihedral);
  EXPECT_LT(sliver(0.001).min_dihedral, thin.min_dihedral);
  EXPECT_GT(fat.min_dihedral, thin.min_dihedral);
  EXPECT_NEAR(thin.radius_edge, std::sqrt(2.0) / 2.0, 1e-3);
  const TetShape flat = sliver(0.0);
  EXPECT_EQ(flat.min_dihedral, 0.0);
  EXPECT_TRUE(std::isinf(flat.radius_edge));
}

// Over a complex: the numbers agree with the tetrahedra one by one (the smallest angle is the
// least of theirs, the shares count them), on the 3-sphere at level 2.
TEST(Quality, TheComplexFiguresAreThoseOfItsTetrahedra) {
  const TetComplex& c = test::sphere3(2);
  const MeshQuality q = measure_quality(c);
  ASSERT_EQ(q.tets, c.num_tets());
  double least = 180.0;
  std::int64_t under_10 = 0;
  for (std::int64_t t = 0; t < c.num_tets(); ++t) {
    const TetShape s = tet_shape(glm::dvec4(c.position[c.vertex(t, 0)]), glm::dvec4(c.position[c.vertex(t, 1)]),
                                 glm::dvec4(c.position[c.vertex(t, 2)]), glm::dvec4(c.position[c.vertex(t, 3)]));
    least = std::min(least, s.min_dihedral);
    under_10 += s.min_dihedral < 10.0;
  }
  EXPECT_EQ(q.min_dihedral, least);
  EXPECT_DOUBLE_EQ(q.below_10, double(under_10) / double(c.num_tets()));
  EXPECT_GT(q.min_dihedral, 0.0);
  EXPECT_LE(q.min_dihedral, q.p1_dihedral + 1e-5);  // the percentile in single precision
  EXPECT_LE(q.radius_edge_median, q.radius_edge_p99);
  EXPECT_LE(q.radius_edge_p99, q.radius_edge_max * (1.0 + 1e-6));
  EXPECT_GE(q.radius_edge_median, std::sqrt(6.0) / 4.0);
  EXPECT_LT(q.edge_min, q.edge_max);
}

}  // namespace
}  // namespace hs
