// Curvature of an immersed 3-manifold phi : P -> R^4 (Laszlo 1990, Section 3.1).
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "meshing/model.h"

namespace hs {

struct Curvature {
  glm::dvec3 principal;  // eigenvalues of the Weingarten map g^-1 h, by decreasing magnitude
  double max_abs = 0.0;  // |principal[0]|, the paper's sample value
  double gauss = 0.0;    // Gauss-Kronecker curvature, principal[0] * principal[1] * principal[2]
  glm::dvec4 normal;     // unit normal N, the generalized cross product of d phi / d p_i
  double first_form[3][3] = {};   // g = J^T J, the metric phi pulls back onto P
  double second_form[3][3] = {};  // h_ij = N . d2 phi / d p_i d p_j
};

// The Weingarten map at p: first fundamental form g = J^T J, second h_ij = N . d2phi_ij, the
// principal curvatures as the eigenvalues of g^-1 h (via the symmetric L^-1 h L^-T with
// g = L L^T, Jacobi rotations). Signs follow N. Throws std::domain_error where phi is not
// an immersion (g singular).
Curvature weingarten(const Immersion& phi, const glm::dvec3& p);

// Eigenvalues of a symmetric 3x3 matrix (cyclic Jacobi rotations; `a` is overwritten).
glm::dvec3 symmetric_eigenvalues(double a[3][3]);

// Which curvature drives the site density.
enum class CurvatureMeasure { MaxPrincipal, GaussKronecker };

}  // namespace hs
