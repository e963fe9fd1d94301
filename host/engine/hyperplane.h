// The cutting hyperplane H = {x : n.x = d} and the 3D coordinates of its points.
#pragma once

#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "files/error.h"

namespace hs {

struct Hyperplane {
  glm::vec4 normal{0.0f, 0.0f, 0.0f, 1.0f};  // unit
  float offset = 0.0f;
  // Orthonormal basis of n's complement: a point x of H has coordinates (x.e1, x.e2, x.e3).
  // For n along an axis it is the other three axes in order (w = d gives plain x, y, z).
  glm::vec4 e1{1, 0, 0, 0}, e2{0, 1, 0, 0}, e3{0, 0, 1, 0};
  // det(e1, e2, e3, n) < 0: the engine then reverses the winding, so an oriented manifold's
  // section faces the same geometric way whatever the basis.
  bool left_handed = false;

  // Normalizes `normal` (without overflow, whatever its scale). Throws ArgumentError (files/error.h)
  // for a zero or non-finite normal, or an offset that is not finite or beyond single
  // precision (|d| > 1e30).
  static Hyperplane make(const glm::dvec4& normal, double offset);
};

}  // namespace hs
