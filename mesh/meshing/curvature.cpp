#include "meshing/curvature.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "complex/normals.h"

namespace hs {

glm::dvec3 symmetric_eigenvalues(double a[3][3]) {
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-30 * (diag + 1e-300)) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // columns
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // rows
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
  }
  return {a[0][0], a[1][1], a[2][2]};
}

Curvature weingarten(const Immersion& phi, const glm::dvec3& p) {
  glm::dvec4 d1[3], d2[3][3];
  phi.derivatives(p, d1, d2);
  Curvature k;
  const glm::dvec4 zero(0.0);
  glm::dvec4 n = tet_normal4(zero, d1[0], d1[1], d1[2]);
  const double len = std::sqrt(glm::dot(n, n));
  if (!(len > 0.0)) throw std::domain_error("phi is not an immersion here (rank < 3)");
  k.normal = n / len;
  double g[3][3], h[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      g[i][j] = glm::dot(d1[i], d1[j]);
      h[i][j] = glm::dot(k.normal, d2[i][j]);
      k.first_form[i][j] = g[i][j];
      k.second_form[i][j] = h[i][j];
    }
  // Cholesky g = L L^T.
  double L[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j <= i; ++j) {
      double s = g[i][j];
      for (int m = 0; m < j; ++m) s -= L[i][m] * L[j][m];
      if (i == j) {
        if (!(s > 0.0)) throw std::domain_error("phi is not an immersion here (g singular)");
        L[i][i] = std::sqrt(s);
      } else {
        L[i][j] = s / L[j][j];
      }
    }
  // Linv = L^-1 (lower triangular), then A = Linv h Linv^T.
  double Li[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int i = 0; i < 3; ++i) {
    Li[i][i] = 1.0 / L[i][i];
    for (int j = 0; j < i; ++j) {
      double s = 0.0;
      for (int m = j; m < i; ++m) s += L[i][m] * Li[m][j];
      Li[i][j] = -s / L[i][i];
    }
  }
  double A[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int m = 0; m < 3; ++m)
        for (int q = 0; q < 3; ++q) s += Li[i][m] * h[m][q] * Li[j][q];
      A[i][j] = s;
    }
  glm::dvec3 ev = symmetric_eigenvalues(A);
  double e[3] = {ev.x, ev.y, ev.z};
  std::sort(e, e + 3, [](double x, double y) { return std::abs(x) > std::abs(y); });
  k.principal = {e[0], e[1], e[2]};
  k.max_abs = std::abs(e[0]);
  k.gauss = e[0] * e[1] * e[2];
  return k;
}

}  // namespace hs
