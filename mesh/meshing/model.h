// Models: an immersion phi : P -> R^4 of a polyhedral model P whose facets are identified in
// pairs (Laszlo 1990, Section 2.1). The mesher needs nothing else, so a new model is a new
// Immersion plus its PolyhedralModel; nothing downstream changes.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace hs {

// phi : P -> R^4 with its first and second partial derivatives.
class Immersion {
 public:
  virtual ~Immersion() = default;
  virtual glm::dvec4 eval(const glm::dvec3& p) const = 0;
  // d1[i] = d phi / d p_i, d2[i][j] = d^2 phi / d p_i d p_j. The default uses central finite
  // differences with step `fd_step` (error O(h^2) ~ 1e-7 for h = 1e-3 on unit-scale models);
  // override with analytic derivatives where they are cheap.
  virtual void derivatives(const glm::dvec3& p, glm::dvec4 d1[3], glm::dvec4 d2[3][3]) const;
  double fd_step = 1e-3;
};

// How the two faces of one axis of a box are identified.
struct FaceRule {
  enum Kind { Periodic, Free, Flip } kind = Periodic;
  int flip_axis = -1;  // Flip: the other axis reflected about the middle of its range
};

// A box [lo, hi] with each axis's faces identified by its rule: the domains that the seam
// construction (meshing/seam_delaunay.h) meshes without constraining the identified faces.
struct BoxFaces {
  glm::dvec3 lo{0.0}, hi{1.0};
  FaceRule rules[3];
  bool identified(int axis) const { return rules[axis].kind != FaceRule::Free; }
};

// A convex polyhedron P with facets identified in pairs.
struct PolyhedralModel {
  std::vector<glm::dvec3> corners;
  // Each facet: its corners in order around it (either direction).
  std::vector<std::vector<int>> facets;
  // Facet `a` is identified with facet `b`: corner facets[a][k] mates with corner
  // facets[b][corner_map[k]]. The identification must be an isometry of the facets.
  struct Pairing {
    int a = 0, b = 0;
    std::vector<int> corner_map;
  };
  std::vector<Pairing> pairings;
  // Set when P is a box made by box_domain (or the cubes): the same identifications, by axis.
  std::optional<BoxFaces> box;

  // Outward unit normal and offset of facet f's plane (n.x = offset on the facet).
  glm::dvec3 facet_normal(int f) const;
  double facet_offset(int f) const;
  // Signed distance to the boundary: > 0 inside, 0 on a facet, < 0 outside.
  double inside_distance(const glm::dvec3& p) const;
  void bounding_box(glm::dvec3& lo, glm::dvec3& hi) const;
  // Throws std::invalid_argument when facets are not planar, P is not convex or a pairing
  // does not match facets of the same size.
  void check() const;
};

struct Model {
  std::string name;
  std::map<std::string, double> params;
  PolyhedralModel domain;
  std::unique_ptr<Immersion> phi;
  std::string describe() const;  // "torus3 a=4 b=2"
};

// The paper's 3-torus (Section 6): P = [0, 2pi]^3 with opposite faces identified by
// translation, coordinates (theta, psi, alpha). Throws std::invalid_argument unless
// a - 1 > b > 1, saying why.
Model make_torus3(double a = 4.0, double b = 2.0);

// The graph of f(x, y, z) = x^2 + y^2 + z^2 over the box P = [-1, 1]^3, no faces identified:
// a 3-ball with boundary (the box's six faces) in R^4, phi(p) = (x, y, z, f(p)). Its sections
// w = w0 are the isosurfaces f = w0 (the paper's Section 2.2): spheres of radius sqrt(w0),
// clipped by the box beyond w0 = 1.
Model make_graph3();

// The Klein bottle times a circle, flat and non-orientable: P = [0, 2pi]^3 in (u, v, s), the
// u faces identified by translation composed with v -> 2pi - v, the others by translation;
// immersed in R^4 as the figure-8 Klein bottle (tube radius r) shifted by a and spun about the
// plane x = 0 by s. An immersion, not an embedding: the figure 8 crosses itself. Throws
// std::invalid_argument unless r > 2 and a > r + 2.
Model make_klein3(double r = 2.5, double a = 6.0);

// The models `hyperslice mesh --model` knows, built from name=value parameters (unset ones
// take their defaults). Throws std::invalid_argument for an unknown model or parameter.
Model make_model(const std::string& name, const std::map<std::string, double>& params);

// The box [lo, hi] (per axis) with each axis's faces identified by its rule: translation,
// none (boundary), or translation composed with a reflection of another axis. Throws
// std::invalid_argument for an empty range or a flip of the axis itself.
PolyhedralModel box_domain(const glm::dvec3& lo, const glm::dvec3& hi, const FaceRule rules[3]);

// The cube [lo, hi]^3 with opposite faces identified by translation (a 3-torus domain).
PolyhedralModel periodic_cube(double lo, double hi);
// The cube [lo, hi]^3 with no identifications (a manifold with boundary).
PolyhedralModel plain_cube(double lo, double hi);

}  // namespace hs
