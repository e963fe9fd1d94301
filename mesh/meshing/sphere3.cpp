#include "meshing/sphere3.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#include "complex/gluing.h"
#include "complex/normals.h"
#include "meshing/spatial_order.h"
#include "meshing/stage_timer.h"

namespace hs {

TetComplex make_sphere3(int level, MeshReport* report, const ProgressFn& progress) {
  if (level < 0 || level > 6)
    throw std::invalid_argument("sphere3: --level must be between 0 and 6, got " + std::to_string(level));
  detail::StageTimer timer(report, progress);
  timer.start("subdivide", "16-cell boundary, level " + std::to_string(level));
  std::vector<glm::dvec4> pos;
  for (int axis = 0; axis < 4; ++axis)
    for (int sign = 0; sign < 2; ++sign) {
      glm::dvec4 p(0.0);
      p[axis] = sign ? -1.0 : 1.0;
      pos.push_back(p);
    }
  std::vector<std::int32_t> tets;
  for (int s = 0; s < 16; ++s)
    for (int axis = 0; axis < 4; ++axis) tets.push_back(2 * axis + ((s >> axis) & 1));
  for (int l = 0; l < level; ++l) {
    std::unordered_map<std::uint64_t, std::int32_t> midpoint;
    auto mid = [&](std::int32_t a, std::int32_t b) {
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      const glm::dvec4 m = pos[a] + pos[b];
      pos.push_back(m / std::sqrt(glm::dot(m, m)));
      const std::int32_t id = static_cast<std::int32_t>(pos.size() - 1);
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<std::int32_t> next;
    next.reserve(tets.size() * 8);
    for (std::size_t t = 0; t < tets.size() / 4; ++t) {
      const std::int32_t v0 = tets[4 * t], v1 = tets[4 * t + 1], v2 = tets[4 * t + 2], v3 = tets[4 * t + 3];
      const std::int32_t m01 = mid(v0, v1), m02 = mid(v0, v2), m03 = mid(v0, v3), m12 = mid(v1, v2),
                         m13 = mid(v1, v3), m23 = mid(v2, v3);
      // Four corner tetrahedra and the octahedron split along the diagonal m02-m13.
      const std::int32_t children[8][4] = {{v0, m01, m02, m03}, {m01, v1, m12, m13},
                                            {m02, m12, v2, m23}, {m03, m13, m23, v3},
                                            {m01, m02, m03, m13}, {m01, m02, m12, m13},
                                            {m02, m03, m13, m23}, {m02, m12, m13, m23}};
      for (const auto& ch : children) next.insert(next.end(), ch, ch + 4);
    }
    tets = std::move(next);
  }
  TetComplex c;
  c.provenance = "sphere3 level=" + std::to_string(level);
  c.position.assign(pos.begin(), pos.end());
  c.tet_vertices = std::move(tets);
  timer.start("renumber");
  renumber_for_locality(c);
  timer.start("orient", std::to_string(c.num_tets()) + " tetrahedra");
  glue_by_points(c, c.tet_vertices, neighbours_by_points(c.tet_vertices));
  orient_by_search(c);
  // Outward 4-normals: the BFS fixes orientation up to one global sign.
  const std::int32_t* v = &c.tet_vertices[0];
  const glm::dvec4 x0(c.position[v[0]]), x1(c.position[v[1]]), x2(c.position[v[2]]), x3(c.position[v[3]]);
  if (glm::dot(tet_normal4(x0, x1, x2, x3), x0 + x1 + x2 + x3) < 0.0) {
    for (std::int64_t t = 0; t < c.num_tets(); ++t) std::swap(c.tet_vertices[4 * t + 2], c.tet_vertices[4 * t + 3]);
    glue_by_points(c, c.tet_vertices, neighbours_by_points(c.tet_vertices));
  }
  detail::finish_complex(c, timer, report);
  if (report) report->sites = c.num_vertices();
  return c;
}

}  // namespace hs
