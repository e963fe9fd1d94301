// The Weingarten map against immersions whose curvatures are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "meshing/curvature.h"
#include "meshing/rng.h"
#include "test_support.h"

namespace hs {
namespace {

// A patch of the round 3-sphere of radius r in hyperspherical coordinates.
class SpherePatch final : public Immersion {
 public:
  explicit SpherePatch(double r) : r_(r) {}
  glm::dvec4 eval(const glm::dvec3& p) const override {
    const double a = p.x, b = p.y, c = p.z;
    return r_ * glm::dvec4(std::cos(a), std::sin(a) * std::cos(b), std::sin(a) * std::sin(b) * std::cos(c),
                           std::sin(a) * std::sin(b) * std::sin(c));
  }
  double r_;
};

class FlatSlab final : public Immersion {
 public:
  glm::dvec4 eval(const glm::dvec3& p) const override { return {2.0 * p.x + p.y, p.y, p.z - p.x, 0.5}; }
};

TEST(Curvature, RoundSpherePatchHasAllPrincipalCurvaturesOneOverR) {
  Rng rng(test::seed());
  for (double r : {0.5, 1.0, 3.0}) {
    const SpherePatch phi(r);
    for (int k = 0; k < 20; ++k) {
      const glm::dvec3 p(rng.uniform(0.4, 2.7), rng.uniform(0.4, 2.7), rng.uniform(0.0, 6.0));
      const Curvature c = weingarten(phi, p);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(c.principal[i]), 1.0 / r, 1e-5 / r) << r;
      EXPECT_NEAR(std::abs(c.gauss), 1.0 / (r * r * r), 1e-4 / (r * r * r));
      EXPECT_NEAR(c.max_abs, 1.0 / r, 1e-5 / r);
      // All three share one sign (the normal is radial).
      EXPECT_GT(c.principal[0] * c.principal[1], 0.0);
      EXPECT_GT(c.principal[0] * c.principal[2], 0.0);
    }
  }
}

TEST(Curvature, AffineImmersionIsFlat) {
  const FlatSlab phi;
  const Curvature c = weingarten(phi, {0.3, -1.2, 2.0});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c.principal[i], 0.0, 1e-6);
  EXPECT_NEAR(c.max_abs, 0.0, 1e-6);
}

// The 3-torus of the paper is a tube of radius 1: principal curvatures are exactly
// 1, cos(theta) / (b + cos(theta)) and cos(psi) cos(theta) / (a + cos(psi) (b + cos(theta))),
// up to a common sign.
TEST(Curvature, Torus3MatchesItsClosedForm) {
  Rng rng(test::seed() + 1);
  for (const auto& [a, b] : {std::pair{4.0, 2.0}, std::pair{6.0, 3.5}}) {
    const Model m = make_torus3(a, b);
    for (int k = 0; k < 50; ++k) {
      const glm::dvec3 p(rng.uniform(0.0, 6.28), rng.uniform(0.0, 6.28), rng.uniform(0.0, 6.28));
      const double ct = std::cos(p.x), cp = std::cos(p.y);
      double expect[3] = {1.0, ct / (b + ct), cp * ct / (a + cp * (b + ct))};
      const Curvature c = weingarten(*m.phi, p);
      double got[3] = {c.principal[0], c.principal[1], c.principal[2]};
      auto by_value = [](double x, double y) { return x < y; };
      // Same set up to a global sign.
      const double sign = std::abs(c.principal[0] - 1.0) < std::abs(c.principal[0] + 1.0) ? 1.0 : -1.0;
      for (double& g : got) g *= sign;
      std::sort(expect, expect + 3, by_value);
      std::sort(got, got + 3, by_value);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expect[i], 1e-9) << "a=" << a << " b=" << b;
    }
  }
}

// The analytic derivatives of torus3 agree with the generic finite differences.
TEST(Curvature, AnalyticDerivativesAgreeWithFiniteDifferences) {
  const Model m = make_torus3();
  Rng rng(test::seed() + 2);
  for (int k = 0; k < 20; ++k) {
    const glm::dvec3 p(rng.uniform(0.0, 6.28), rng.uniform(0.0, 6.28), rng.uniform(0.0, 6.28));
    glm::dvec4 a1[3], a2[3][3], f1[3], f2[3][3];
    m.phi->derivatives(p, a1, a2);
    m.phi->Immersion::derivatives(p, f1, f2);
    for (int i = 0; i < 3; ++i) {
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(a1[i][c], f1[i][c], 1e-5);
      for (int j = 0; j < 3; ++j)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a2[i][j][c], f2[i][j][c], 1e-4);
    }
  }
}

TEST(Curvature, DegenerateMapIsRefused) {
  class Collapse final : public Immersion {
   public:
    glm::dvec4 eval(const glm::dvec3& p) const override { return {p.x, p.y, 0.0, 0.0}; }
  } phi;
  EXPECT_THROW(weingarten(phi, {0.0, 0.0, 0.0}), std::domain_error);
}

}  // namespace
}  // namespace hs
