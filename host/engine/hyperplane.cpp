#include "engine/hyperplane.h"

#include "files/error.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace hs {

Hyperplane Hyperplane::make(const glm::dvec4& normal, double offset) {
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(normal[i])) throw ArgumentError("the hyperplane normal must be finite");
  if (!std::isfinite(offset)) throw ArgumentError("the hyperplane offset must be finite");
  if (std::abs(offset) > 1e30)
    throw ArgumentError("the hyperplane offset is beyond single precision (|d| <= 1e30)");
  // Scaled by its largest component first, so that no square overflows or underflows: a
  // normal of 1e200 or 1e-200 is as good as any other.
  double big = 0.0;
  for (int i = 0; i < 4; ++i) big = std::max(big, std::abs(normal[i]));
  if (!(big > 0.0)) throw ArgumentError("the hyperplane normal must not be zero");
  const glm::dvec4 scaled = normal / big;
  const glm::dvec4 n = scaled / glm::length(scaled);
  // Gram-Schmidt on the axes in order, leaving out the one most aligned with n.
  int skip = 0;
  for (int i = 1; i < 4; ++i)
    if (std::abs(n[i]) > std::abs(n[skip])) skip = i;
  glm::dvec4 basis[3];
  int k = 0;
  for (int i = 0; i < 4; ++i) {
    if (i == skip) continue;
    glm::dvec4 e(0.0);
    e[i] = 1.0;
    e -= glm::dot(e, n) * n;
    for (int j = 0; j < k; ++j) e -= glm::dot(e, basis[j]) * basis[j];
    basis[k++] = e / glm::length(e);
  }
  Hyperplane h;
  h.normal = glm::vec4(n);
  h.offset = static_cast<float>(offset);
  h.e1 = glm::vec4(basis[0]);
  h.e2 = glm::vec4(basis[1]);
  h.e3 = glm::vec4(basis[2]);
  const glm::dmat4 frame(basis[0], basis[1], basis[2], n);
  h.left_handed = glm::determinant(frame) < 0.0;
  return h;
}

}  // namespace hs
