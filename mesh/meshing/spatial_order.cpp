#include "meshing/spatial_order.h"

#include <algorithm>
#include <array>

#include <glm/common.hpp>

#include "files/huge_pages.h"


namespace hs {

std::uint64_t hilbert_key4(const glm::dvec4& p, const glm::dvec4& lo, const glm::dvec4& hi) {
  constexpr int bits = 16, dims = 4;
  std::uint32_t x[dims];
  for (int i = 0; i < dims; ++i) {
    const double span = hi[i] - lo[i];
    const double t = span > 0.0 ? (p[i] - lo[i]) / span : 0.0;
    x[i] = static_cast<std::uint32_t>(std::clamp(t, 0.0, 1.0) * 65535.0);
  }
  // Skilling's "axes to transpose" (AIP Conf. Proc. 707, 2004): inverse undo, then Gray code.
  const std::uint32_t top = 1u << (bits - 1);
  for (std::uint32_t q = top; q > 1; q >>= 1) {
    const std::uint32_t mask = q - 1;
    for (int i = 0; i < dims; ++i) {
      if (x[i] & q) {
        x[0] ^= mask;
      } else {
        const std::uint32_t t = (x[0] ^ x[i]) & mask;
        x[0] ^= t;
        x[i] ^= t;
      }
    }
  }
  for (int i = 1; i < dims; ++i) x[i] ^= x[i - 1];
  std::uint32_t t = 0;
  for (std::uint32_t q = top; q > 1; q >>= 1)
    if (x[dims - 1] & q) t ^= q - 1;
  for (int i = 0; i < dims; ++i) x[i] ^= t;
  std::uint64_t key = 0;
  for (int b = bits - 1; b >= 0; --b)
    for (int i = 0; i < dims; ++i) key = (key << 1) | ((x[i] >> b) & 1u);
  return key;
}

std::vector<std::int32_t> hilbert_vertex_order(const std::vector<glm::dvec4>& positions) {
  glm::dvec4 lo(0.0), hi(0.0);
  if (!positions.empty()) lo = hi = positions[0];
  for (const auto& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  std::vector<std::pair<std::uint64_t, std::int32_t>> keyed(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v)
    keyed[v] = {hilbert_key4(positions[v], lo, hi), static_cast<std::int32_t>(v)};
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::int32_t> new_id(positions.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) new_id[keyed[k].second] = static_cast<std::int32_t>(k);
  return new_id;
}

std::vector<std::int64_t> tet_order_by_vertices(const std::vector<std::int32_t>& tet_vertices) {
  struct Keyed {
    Quad v;  // the vertex ids ascending
    std::int64_t tet;
    bool operator<(const Keyed& o) const { return v != o.v ? v < o.v : tet < o.tet; }
  };
  const std::size_t T = tet_vertices.size() / 4;
  HugeArray<Keyed> keyed(T, Keyed{}), sorted(T, Keyed{});
  std::int32_t ids = 0;
  for (std::size_t t = 0; t < T; ++t) {
    for (int i = 0; i < 4; ++i) keyed[t].v[i] = tet_vertices[4 * t + i];
    std::sort(keyed[t].v.begin(), keyed[t].v.end());
    keyed[t].tet = static_cast<std::int64_t>(t);
    ids = std::max(ids, keyed[t].v[3] + 1);
  }
  bucket_sort(keyed.data(), T, static_cast<std::size_t>(ids), [](const Keyed& k) { return k.v[0]; }, sorted.data(),
              hardware_threads());
  std::vector<std::int64_t> order(T);
  for (std::size_t k = 0; k < T; ++k) order[k] = sorted[k].tet;
  return order;
}

void renumber_for_locality(TetComplex& c, std::vector<std::vector<std::int32_t>*> tet_payload,
                           std::vector<std::int64_t>* tet_order) {
  std::vector<glm::dvec4> pos(c.position.begin(), c.position.end());
  const std::vector<std::int32_t> new_id = hilbert_vertex_order(pos);
  const std::size_t V = pos.size();
  std::vector<glm::vec4> position(V), normal4(c.normal4.empty() ? 0 : V);
  std::vector<glm::vec3> param(c.param.empty() ? 0 : V);
  for (std::size_t v = 0; v < V; ++v) {
    position[new_id[v]] = c.position[v];
    if (!param.empty()) param[new_id[v]] = c.param[v];
    if (!normal4.empty()) normal4[new_id[v]] = c.normal4[v];
  }
  c.position = std::move(position);
  c.param = std::move(param);
  c.normal4 = std::move(normal4);
  for (auto& v : c.tet_vertices) v = new_id[v];
  const std::vector<std::int64_t> order = tet_order_by_vertices(c.tet_vertices);
  auto permute = [&](std::vector<std::int32_t>& a) {
    std::vector<std::int32_t> b(a.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      for (int i = 0; i < 4; ++i) b[4 * k + i] = a[4 * order[k] + i];
    a = std::move(b);
  };
  permute(c.tet_vertices);
  for (auto* p : tet_payload) permute(*p);
  if (tet_order) *tet_order = order;
}

}  // namespace hs
