// The motions of a box with identified faces: the translations (and the glides of a `flip`)
// that carry P onto the copies of P around it in its universal cover (docs/DESIGN.md, "The
// seams"). The seam construction copies sites through them; the relaxation wraps moved sites
// back with them.
#pragma once

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "meshing/model.h"

namespace hs {

// u -> sign * u + shift on the box's normalized coordinates u = (p - lo) / (hi - lo): an
// isometry of R^3 that maps the tiling by copies of P onto itself.
struct Motion {
  std::array<int, 3> sign{1, 1, 1};
  std::array<int, 3> shift{0, 0, 0};
  bool identity() const { return sign == std::array<int, 3>{1, 1, 1} && shift == std::array<int, 3>{0, 0, 0}; }
  glm::dvec3 apply(const BoxFaces& box, const glm::dvec3& p) const;
  // outer after this.
  Motion then(const Motion& outer) const;
  Motion inverse() const;
  bool operator==(const Motion& o) const { return sign == o.sign && shift == o.shift; }
};

// The motions that carry P onto the copies of P touching it: every word T0^i T1^j T2^k of the
// axes' face pairings with i, j, k in {-1, 0, 1} (0 for a free axis), identity excluded. A
// pairing translates its axis by the box's extent and, for a flip, reflects the other axis
// about its middle; the words reach each neighbouring copy once (a flip maps copy -j to j).
std::vector<Motion> neighbour_motions(const BoxFaces& box);

// The point of P equivalent to p (p within one box extent of P along identified axes): moved
// back through identified faces, clamped onto P along free ones. `moved`, when given, receives
// the motion applied (identity when p was inside).
glm::dvec3 wrap_into(const BoxFaces& box, const glm::dvec3& p, Motion* moved = nullptr);

}  // namespace hs
