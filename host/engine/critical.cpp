#include "engine/critical.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "common/lower_link.h"
#include "engine/engine_internal.h"

namespace hs {

std::optional<CriticalPoint> classify_link(std::uint32_t code, std::int32_t vertex, float offset) {
  if (code & HS_LINK_OVERFLOW)
    throw std::logic_error("vertex " + std::to_string(vertex) + " has an unfinished link code");
  const int a = static_cast<int>(code & 255u), b = static_cast<int>((code >> 8) & 255u);
  const int m = static_cast<int>((code >> 16) & 255u), b_free = static_cast<int>((code >> 24) & 63u);
  CriticalPoint p;
  p.vertex = vertex;
  p.offset = offset;
  p.boundary = (code & HS_LINK_BOUNDARY) != 0;
  int chi_lower = 0;  // Euler characteristic of K-
  if (!p.boundary) {
    if (a == 0) {
      p.lower_betti = {1, 0, 0, 0};
    } else if (b == 0) {
      p.lower_betti = {0, 0, 0, 1};
      chi_lower = 2;
    } else {
      p.lower_betti = {0, a - 1, b - 1, 0};
      chi_lower = a - (b - 1);
    }
  } else {
    p.lower_betti = {a == 0 ? 1 : 0, std::max(a - 1, 0), b_free, 0};
    chi_lower = a - b_free;
    // K- n C: m / 2 arcs; with m = 0 the whole circle when no upper component reaches C.
    const bool circle_lower = m == 0 && b - b_free == 0;
    if (m > 0) p.boundary_betti = {0, m / 2 - 1, 0};
    else if (circle_lower) p.boundary_betti = {0, 0, 1};
    else p.boundary_betti = {1, 0, 0};
    const int chi_c = m / 2;
    p.euler_change = -(1 - chi_c);
  }
  p.euler_change += 2 * (1 - chi_lower);
  const auto critical_dims = [](const auto& betti) {
    int first = -1, count = 0, sum = 0;
    for (std::size_t k = 0; k < betti.size(); ++k)
      if (betti[k] > 0) {
        if (first < 0) first = static_cast<int>(k);
        ++count;
        sum += betti[k];
      }
    return std::array<int, 3>{first, count, sum};
  };
  const auto inner = critical_dims(p.lower_betti);
  const bool boundary_arc = p.boundary && p.boundary_betti == std::array<int, 3>{0, 0, 0};
  if (p.boundary && !boundary_arc) {
    const auto on_c = critical_dims(p.boundary_betti);
    p.index = on_c[0];  // dims -1, 0, 1 of the circle's part: index 0, 1, 2 on the boundary
    p.multiplicity = on_c[2];
    return p;
  }
  if (inner[1] == 0) return std::nullopt;  // a disc (or, on the boundary, a half-disc): regular
  p.index = inner[1] == 1 ? inner[0] : -1;
  p.multiplicity = inner[2];
  return p;
}

void host_vertex_links(const VertexStar& star, const hs_int4* tets, const hs_uint* glue, const float* height,
                       const hs_uint* vertices, std::size_t count, hs_uint* code) {
  const std::size_t capacity = star.max_link;
  std::vector<hs_int> ids(capacity), parent(capacity);
  std::vector<hs_uchar> flags(capacity);
  for (std::size_t k = 0; k < count; ++k) {
    const hs_int v = static_cast<hs_int>(vertices ? vertices[k] : k);
    code[k] = hs_vertex_link(v, star.begin.data(), star.corner.data(), tets, glue, height,
                             static_cast<hs_int>(capacity), ids.data(), parent.data(), flags.data());
  }
}

std::vector<CriticalPoint> find_critical_points(Engine& engine, const Hyperplane& h) {
  std::vector<std::uint32_t> code;
  std::vector<float> height;
  engine.vertex_links(h, code, height);
  if (code.empty()) throw std::invalid_argument("the complex has no vertices: nothing is critical");
  std::vector<CriticalPoint> points;
  for (std::size_t v = 0; v < code.size(); ++v)
    if (auto p = classify_link(code[v], static_cast<std::int32_t>(v), height[v])) points.push_back(*p);
  std::sort(points.begin(), points.end(), [](const CriticalPoint& x, const CriticalPoint& y) {
    return x.offset < y.offset || (x.offset == y.offset && x.vertex < y.vertex);
  });
  return points;
}

}  // namespace hs
