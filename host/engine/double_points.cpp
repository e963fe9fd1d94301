#include "engine/double_points.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>

namespace hs {

std::vector<hs_float4> jittered_positions(const ResidentArray<hs_float4>& pos, const ResidentArray<hs_int4>& tets) {
  std::vector<float> edge;
  edge.reserve(tets.size());
  for (const hs_int4& t : tets) {  // one edge per tetrahedron is a fair sample
    const hs_float4 d = pos[t.y] - pos[t.x];
    edge.push_back(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z + d.w * d.w));
  }
  float typical = 0.0f;
  if (!edge.empty()) {
    std::nth_element(edge.begin(), edge.begin() + edge.size() / 2, edge.end());
    typical = edge[edge.size() / 2];
  }
  const float delta = kDoublePointJitter * typical;
  std::vector<hs_float4> out(pos.size());
  for (std::size_t v = 0; v < pos.size(); ++v) {
    float j[4];
    std::uint32_t h = static_cast<std::uint32_t>(v) * 0x9E3779B9u + 0x7F4A7C15u;
    for (float& x : j) {  // splitmix-style rounds: four values in [-1, 1)
      h ^= h >> 16;
      h *= 0x85EBCA6Bu;
      h ^= h >> 13;
      h *= 0xC2B2AE35u;
      h ^= h >> 16;
      x = static_cast<float>(h >> 8) * (2.0f / 16777216.0f) - 1.0f;
      h += 0x9E3779B9u;
    }
    out[v] = pos[v] + delta * hs_float4(j[0], j[1], j[2], j[3]);
  }
  return out;
}

std::size_t DoublePointIndex::bytes() const { return (box.size() + node_box.size()) * sizeof(hs_float4); }

DoublePointIndex make_double_point_index(const std::vector<hs_float4>& pos, const ResidentArray<hs_int4>& tets) {
  DoublePointIndex ix;
  const std::size_t T = tets.size();
  ix.box.resize(2 * T);
  for (std::size_t t = 0; t < T; ++t) {
    const hs_int4 v = tets[t];
    hs_float4 lo = pos[v.x], hi = pos[v.x];
    for (const hs_int i : {v.y, v.z, v.w}) {
      lo = glm::min(lo, pos[i]);
      hi = glm::max(hi, pos[i]);
    }
    ix.box[2 * t] = lo;
    ix.box[2 * t + 1] = hi;
  }
  const std::size_t leaves_needed = std::max<std::size_t>(1, (T + HS_DP_LEAF - 1) / HS_DP_LEAF);
  hs_uint leaves = 1;
  while (leaves < leaves_needed) leaves <<= 1;
  ix.tree.leaves = leaves;
  constexpr float inf = std::numeric_limits<float>::infinity();
  ix.node_box.assign(4 * std::size_t{leaves}, hs_float4(inf));
  for (std::size_t i = 1; i < 2 * std::size_t{leaves}; ++i) ix.node_box[2 * i + 1] = hs_float4(-inf);
  for (std::size_t t = 0; t < T; ++t) {
    const std::size_t node = leaves + t / HS_DP_LEAF;
    ix.node_box[2 * node] = glm::min(ix.node_box[2 * node], ix.box[2 * t]);
    ix.node_box[2 * node + 1] = glm::max(ix.node_box[2 * node + 1], ix.box[2 * t + 1]);
  }
  for (std::size_t node = leaves - 1; node >= 1; --node) {
    ix.node_box[2 * node] = glm::min(ix.node_box[4 * node], ix.node_box[4 * node + 2]);
    ix.node_box[2 * node + 1] = glm::max(ix.node_box[4 * node + 1], ix.node_box[4 * node + 3]);
  }
  return ix;
}

DoublePairSearch brute_force_double_pairs(const std::vector<hs_float4>& pos, const ResidentArray<hs_int4>& tets) {
  DoublePairSearch out;
  const auto T = static_cast<std::int32_t>(tets.size());
  std::vector<hs_float4> lo(T), hi(T);
  for (std::int32_t t = 0; t < T; ++t) {
    const hs_int4 v = tets[t];
    lo[t] = glm::min(glm::min(pos[v.x], pos[v.y]), glm::min(pos[v.z], pos[v.w]));
    hi[t] = glm::max(glm::max(pos[v.x], pos[v.y]), glm::max(pos[v.z], pos[v.w]));
  }
  for (std::int32_t a = 0; a < T; ++a) {
    const hs_int4 v = tets[a];
    const hs_float4 xa[4] = {pos[v.x], pos[v.y], pos[v.z], pos[v.w]};
    const hs_float4 na = hs_tet_normal4(xa[0], xa[1], xa[2], xa[3]);
    hs_float4 ra[3];
    hs_dp_dual_frame(xa, na, ra);
    for (std::int32_t b = a + 1; b < T; ++b) {
      if (!hs_dp_boxes_overlap(lo[a], hi[a], lo[b], hi[b])) continue;
      const int kind = hs_dp_classify_pair(a, v, xa, na, ra, b, tets[b], pos.data());
      out.candidates += kind > 0;
      if (kind == 2) out.hits.emplace_back(a, b);
    }
  }
  return out;
}

std::size_t search_double_pairs_of_leaf(std::uint32_t j, const DoublePointIndex& index, const std::vector<hs_float4>& pos,
                                        const ResidentArray<hs_int4>& tets,
                                        std::vector<std::pair<std::int32_t, std::int32_t>>& hits) {
  const auto T = static_cast<hs_uint>(tets.size());
  hs_uint candidates = 0;
  constexpr hs_uint kRoom = 32;
  hs_int ra[kRoom], rb[kRoom];
  const hs_uint found = hs_dp_search_leaf(j, T, tets.data(), pos.data(), index.box.data(), index.node_box.data(),
                                          index.tree, kRoom, ra, rb, &candidates);
  if (found <= kRoom) {
    for (hs_uint k = 0; k < found; ++k) hits.emplace_back(ra[k], rb[k]);
    return candidates;
  }
  std::vector<hs_int> va(found), vb(found);
  hs_dp_search_leaf(j, T, tets.data(), pos.data(), index.box.data(), index.node_box.data(), index.tree, found,
                    va.data(), vb.data(), &candidates);
  for (hs_uint k = 0; k < found; ++k) hits.emplace_back(va[k], vb[k]);
  return candidates;
}

DoublePairSearch search_double_pairs(const DoublePointIndex& index, const std::vector<hs_float4>& pos,
                                     const ResidentArray<hs_int4>& tets) {
  DoublePairSearch out;
  const std::uint32_t L = double_point_leaves(tets.size());
  for (std::uint32_t j = 0; j < L; ++j) out.candidates += search_double_pairs_of_leaf(j, index, pos, tets, out.hits);
  std::sort(out.hits.begin(), out.hits.end());
  return out;
}

DoublePolygon double_polygon(std::int32_t a, std::int32_t b, const std::vector<hs_float4>& pos,
                             const ResidentArray<hs_int4>& tets) {
  hs_float4 x[HS_DP_MAX_VERTICES];
  hs_int k[HS_DP_MAX_VERTICES * HS_DP_KEY_WORDS];
  const hs_uint n = hs_dp_polygon(a, tets[a], b, tets[b], pos.data(), x, k);
  DoublePolygon p;
  p.a = a;
  p.b = b;
  for (hs_uint i = 0; i < n; ++i) {
    p.x.push_back(x[i]);
    std::array<std::int32_t, HS_DP_KEY_WORDS> key{};
    std::copy(k + HS_DP_KEY_WORDS * i, k + HS_DP_KEY_WORDS * (i + 1), key.begin());
    p.key.push_back(key);
  }
  return p;
}

}  // namespace hs
