#include "complex/normals.h"

#include <cmath>

namespace hs {

glm::dvec4 tet_normal4(const glm::dvec4& x0, const glm::dvec4& x1, const glm::dvec4& x2,
                       const glm::dvec4& x3) {
  const glm::dvec4 a = x1 - x0, b = x2 - x0, e = x3 - x0;
  // minor(j): 3x3 determinant of rows a, b, e without column j.
  auto minor = [&](int j) {
    int k[3], n = 0;
    for (int m = 0; m < 4; ++m)
      if (m != j) k[n++] = m;
    return a[k[0]] * (b[k[1]] * e[k[2]] - b[k[2]] * e[k[1]]) -
           a[k[1]] * (b[k[0]] * e[k[2]] - b[k[2]] * e[k[0]]) +
           a[k[2]] * (b[k[0]] * e[k[1]] - b[k[1]] * e[k[0]]);
  };
  return glm::dvec4(-minor(0), minor(1), -minor(2), minor(3));
}

void compute_vertex_normals(TetComplex& c) {
  const std::int64_t V = c.num_vertices(), T = c.num_tets();
  std::vector<glm::dvec4> sum(V, glm::dvec4(0.0));
  for (std::int64_t t = 0; t < T; ++t) {
    const std::int32_t* v = &c.tet_vertices[4 * t];
    glm::dvec4 n = tet_normal4(glm::dvec4(c.position[v[0]]), glm::dvec4(c.position[v[1]]),
                               glm::dvec4(c.position[v[2]]), glm::dvec4(c.position[v[3]]));
    for (int i = 0; i < 4; ++i) sum[v[i]] += n;
  }
  c.normal4.resize(V);
  for (std::int64_t v = 0; v < V; ++v) {
    double len = std::sqrt(sum[v].x * sum[v].x + sum[v].y * sum[v].y + sum[v].z * sum[v].z +
                           sum[v].w * sum[v].w);
    c.normal4[v] = len > 0.0 ? glm::vec4(sum[v] / len) : glm::vec4(0.0f);
  }
}

}  // namespace hs
