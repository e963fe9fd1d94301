#include "meshing/model.h"

#include <cmath>
#include <limits>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace hs {

void Immersion::derivatives(const glm::dvec3& p, glm::dvec4 d1[3], glm::dvec4 d2[3][3]) const {
  const double h = fd_step;
  const glm::dvec4 f0 = eval(p);
  glm::dvec4 fp[3], fm[3];
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 e(0.0);
    e[i] = h;
    fp[i] = eval(p + e);
    fm[i] = eval(p - e);
    d1[i] = (fp[i] - fm[i]) / (2.0 * h);
    d2[i][i] = (fp[i] - 2.0 * f0 + fm[i]) / (h * h);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      glm::dvec3 ei(0.0), ej(0.0);
      ei[i] = h;
      ej[j] = h;
      d2[i][j] = d2[j][i] =
          (eval(p + ei + ej) - eval(p + ei - ej) - eval(p - ei + ej) + eval(p - ei - ej)) /
          (4.0 * h * h);
    }
}

glm::dvec3 PolyhedralModel::facet_normal(int f) const {
  const auto& c = facets[f];
  glm::dvec3 n(0.0), centroid(0.0);
  for (std::size_t k = 0; k < c.size(); ++k) {
    n += glm::cross(corners[c[k]], corners[c[(k + 1) % c.size()]]);
    centroid += corners[c[k]];
  }
  n = glm::normalize(n);
  centroid /= double(c.size());
  // Corner order may go either way round: point the normal away from P's centre.
  glm::dvec3 centre(0.0);
  for (const auto& q : corners) centre += q;
  centre /= double(corners.size());
  return glm::dot(n, centroid - centre) < 0.0 ? -n : n;
}

double PolyhedralModel::facet_offset(int f) const {
  return glm::dot(facet_normal(f), corners[facets[f][0]]);
}

double PolyhedralModel::inside_distance(const glm::dvec3& p) const {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < facets.size(); ++f)
    d = std::min(d, facet_offset(int(f)) - glm::dot(facet_normal(int(f)), p));
  return d;
}

void PolyhedralModel::bounding_box(glm::dvec3& lo, glm::dvec3& hi) const {
  lo = glm::dvec3(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const auto& q : corners) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
}

void PolyhedralModel::check() const {
  glm::dvec3 lo, hi;
  bounding_box(lo, hi);
  const double tol = 1e-9 * (1.0 + glm::length(hi - lo));
  for (std::size_t f = 0; f < facets.size(); ++f) {
    if (facets[f].size() < 3)
      throw std::invalid_argument("facet " + std::to_string(f) + " has fewer than 3 corners");
    const glm::dvec3 n = facet_normal(int(f));
    const double off = facet_offset(int(f));
    for (int k : facets[f])
      if (std::abs(glm::dot(n, corners[k]) - off) > tol)
        throw std::invalid_argument("facet " + std::to_string(f) + " is not planar");
    for (const auto& q : corners)
      if (glm::dot(n, q) - off > tol)
        throw std::invalid_argument("P is not convex (facet " + std::to_string(f) + ")");
  }
  for (const auto& pr : pairings)
    if (facets[pr.a].size() != facets[pr.b].size() || pr.corner_map.size() != facets[pr.a].size())
      throw std::invalid_argument("pairing of facets " + std::to_string(pr.a) + " and " +
                                  std::to_string(pr.b) + " does not match their corners");
}

namespace {

// The shortest decimal that reads back as v exactly (4 stays "4", 4.0000001 is not rounded).
std::string round_trip(double v) {
  for (int digits = 6; digits <= 17; ++digits) {
    std::ostringstream s;
    s << std::setprecision(digits) << v;
    if (std::stod(s.str()) == v) return s.str();
  }
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

}  // namespace

std::string Model::describe() const {
  std::ostringstream s;
  s << name;
  for (const auto& [k, v] : params) s << ' ' << k << '=' << round_trip(v);
  return s.str();
}

namespace {

// Corner index of the cube corner with bits (x, y, z).
int cube_corner(int x, int y, int z) { return x | (y << 1) | (z << 2); }

PolyhedralModel cube(double lo, double hi, bool periodic) {
  PolyhedralModel m;
  for (int k = 0; k < 8; ++k)
    m.corners.push_back(glm::dvec3(k & 1 ? hi : lo, k & 2 ? hi : lo, k & 4 ? hi : lo));
  // Facets 2*axis + side; corners listed in the same (u, v) order on both sides, so a
  // translation identifies facet 2*axis with 2*axis + 1 corner by corner.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      std::vector<int> f;
      const int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (const auto& q : uv) {
        int bits[3];
        bits[axis] = side;
        bits[u] = q[0];
        bits[v] = q[1];
        f.push_back(cube_corner(bits[0], bits[1], bits[2]));
      }
      m.facets.push_back(f);
    }
    if (periodic) m.pairings.push_back({2 * axis, 2 * axis + 1, {0, 1, 2, 3}});
  }
  BoxFaces box;
  box.lo = glm::dvec3(lo);
  box.hi = glm::dvec3(hi);
  for (auto& r : box.rules) r.kind = periodic ? FaceRule::Periodic : FaceRule::Free;
  m.box = box;
  return m;
}

class Torus3Immersion final : public Immersion {
 public:
  Torus3Immersion(double a, double b) : a_(a), b_(b) {}
  glm::dvec4 eval(const glm::dvec3& p) const override {
    const double th = p.x, ps = p.y, al = p.z;
    const double r = b_ + std::cos(th);
    const double R = a_ + std::cos(ps) * r;
    return {std::cos(al) * R, std::sin(ps) * r, std::sin(th), std::sin(al) * R};
  }
  void derivatives(const glm::dvec3& p, glm::dvec4 d1[3], glm::dvec4 d2[3][3]) const override {
    const double ct = std::cos(p.x), st = std::sin(p.x), cp = std::cos(p.y), sp = std::sin(p.y),
                 ca = std::cos(p.z), sa = std::sin(p.z);
    const double r = b_ + ct, R = a_ + cp * r;
    // dR/dtheta = -cp st, dR/dpsi = -sp r, d2R: tt = -cp ct, tp = sp st, pp = -cp r.
    const double Rt = -cp * st, Rp = -sp * r, Rtt = -cp * ct, Rtp = sp * st, Rpp = -cp * r;
    d1[0] = {ca * Rt, -sp * st, ct, sa * Rt};
    d1[1] = {ca * Rp, cp * r, 0.0, sa * Rp};
    d1[2] = {-sa * R, 0.0, 0.0, ca * R};
    d2[0][0] = {ca * Rtt, -sp * ct, -st, sa * Rtt};
    d2[0][1] = d2[1][0] = {ca * Rtp, -cp * st, 0.0, sa * Rtp};
    d2[1][1] = {ca * Rpp, -sp * r, 0.0, sa * Rpp};
    d2[0][2] = d2[2][0] = {-sa * Rt, 0.0, 0.0, ca * Rt};
    d2[1][2] = d2[2][1] = {-sa * Rp, 0.0, 0.0, ca * Rp};
    d2[2][2] = {-ca * R, 0.0, 0.0, -sa * R};
  }

 private:
  double a_, b_;
};

// The graph of f = x^2 + y^2 + z^2: phi(p) = (x, y, z, f(p)).
class Graph3Immersion final : public Immersion {
 public:
  glm::dvec4 eval(const glm::dvec3& p) const override { return {p.x, p.y, p.z, glm::dot(p, p)}; }
  void derivatives(const glm::dvec3& p, glm::dvec4 d1[3], glm::dvec4 d2[3][3]) const override {
    for (int i = 0; i < 3; ++i) {
      d1[i] = glm::dvec4(0.0);
      d1[i][i] = 1.0;
      d1[i].w = 2.0 * p[i];
      for (int j = 0; j < 3; ++j) d2[i][j] = glm::dvec4(0.0, 0.0, 0.0, i == j ? 2.0 : 0.0);
    }
  }
};

// The figure-8 Klein bottle (u, v), its figure-8 cross-section turning half a turn as u goes
// round (so (u + 2pi, v) ~ (u, -v)), spun about the plane x = 0 by s after a shift by a in x.
class Klein3Immersion final : public Immersion {
 public:
  Klein3Immersion(double r, double a) : r_(r), a_(a) {}
  glm::dvec4 eval(const glm::dvec3& p) const override {
    const double u = p.x, v = p.y, s = p.z;
    const double q = r_ + std::cos(u / 2) * std::sin(v) - std::sin(u / 2) * std::sin(2 * v);
    const double x = a_ + q * std::cos(u), y = q * std::sin(u);
    const double z = std::sin(u / 2) * std::sin(v) + std::cos(u / 2) * std::sin(2 * v);
    return {x * std::cos(s), y, z, x * std::sin(s)};
  }

 private:
  double r_, a_;
};

}  // namespace

Model make_klein3(double r, double a) {
  if (!(std::isfinite(r) && std::isfinite(a) && r > 2.0 && a > r + 2.0))
    throw std::invalid_argument("klein3: needs r > 2 (the figure 8 must not reach its axis) and a > r + 2 (the "
                                "Klein bottle must lie in x > 0 to be spun)");
  Model m;
  m.name = "klein3";
  m.params = {{"r", r}, {"a", a}};
  // The u faces: translation composed with the reflection v -> 2pi - v; v and s periodic.
  FaceRule rules[3];
  rules[0].kind = FaceRule::Flip;
  rules[0].flip_axis = 1;
  m.domain = box_domain(glm::dvec3(0.0), glm::dvec3(2.0 * M_PI), rules);
  m.phi = std::make_unique<Klein3Immersion>(r, a);
  return m;
}

Model make_graph3() {
  Model m;
  m.name = "graph3";
  m.domain = plain_cube(-1.0, 1.0);
  m.phi = std::make_unique<Graph3Immersion>();
  return m;
}

PolyhedralModel box_domain(const glm::dvec3& lo, const glm::dvec3& hi, const FaceRule rules[3]) {
  for (int a = 0; a < 3; ++a) {
    if (!(lo[a] < hi[a])) throw std::invalid_argument("axis " + std::to_string(a) + ": the range is empty");
    if (rules[a].kind == FaceRule::Flip && (rules[a].flip_axis < 0 || rules[a].flip_axis > 2 || rules[a].flip_axis == a))
      throw std::invalid_argument("axis " + std::to_string(a) + ": a flip must reflect another axis");
  }
  PolyhedralModel m = cube(0.0, 1.0, false);
  for (auto& c : m.corners) c = lo + c * (hi - lo);
  for (int a = 0; a < 3; ++a) {
    if (rules[a].kind == FaceRule::Free) continue;
    std::vector<int> map{0, 1, 2, 3};
    if (rules[a].kind == FaceRule::Flip) {
      // Facet corners run (u, v) = (0,0), (1,0), (1,1), (0,1) with u = a+1, v = a+2 (mod 3).
      map = rules[a].flip_axis == (a + 1) % 3 ? std::vector<int>{1, 0, 3, 2} : std::vector<int>{3, 2, 1, 0};
    }
    m.pairings.push_back({2 * a, 2 * a + 1, map});
  }
  m.box = BoxFaces{lo, hi, {rules[0], rules[1], rules[2]}};
  return m;
}

PolyhedralModel periodic_cube(double lo, double hi) { return cube(lo, hi, true); }
PolyhedralModel plain_cube(double lo, double hi) { return cube(lo, hi, false); }

Model make_torus3(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b))
    throw std::invalid_argument("torus3: a and b must be finite numbers");
  if (!(b > 1.0))
    throw std::invalid_argument("torus3: b must exceed 1 (the theta-circle of radius 1 would "
                                "cross the psi-axis), got b=" + std::to_string(b));
  if (!(a - 1.0 > b))
    throw std::invalid_argument("torus3: a - 1 must exceed b (the 2-tori would cross the "
                                "alpha-axis), got a=" + std::to_string(a) + " b=" +
                                std::to_string(b));
  Model m;
  m.name = "torus3";
  m.params = {{"a", a}, {"b", b}};
  m.domain = periodic_cube(0.0, 2.0 * M_PI);
  m.phi = std::make_unique<Torus3Immersion>(a, b);
  return m;
}

Model make_model(const std::string& name, const std::map<std::string, double>& params) {
  if (name == "torus3") {
    for (const auto& [k, v] : params)
      if (k != "a" && k != "b")
        throw std::invalid_argument("torus3 has parameters a and b, not '" + k + "'");
    auto get = [&](const char* k, double d) {
      auto it = params.find(k);
      return it == params.end() ? d : it->second;
    };
    return make_torus3(get("a", 4.0), get("b", 2.0));
  }
  if (name == "klein3") {
    for (const auto& [k, v] : params)
      if (k != "r" && k != "a") throw std::invalid_argument("klein3 has parameters r and a, not '" + k + "'");
    auto get = [&](const char* k, double d) {
      auto it = params.find(k);
      return it == params.end() ? d : it->second;
    };
    return make_klein3(get("r", 2.5), get("a", 6.0));
  }
  if (name == "graph3") {
    if (!params.empty()) throw std::invalid_argument("graph3 has no parameters");
    return make_graph3();
  }
  throw std::invalid_argument("unknown model '" + name + "' (known: torus3, graph3, klein3, sphere3)");
}

}  // namespace hs
