// The self-check's program (docs/DESIGN.md, "Self-intersections"), written once for every
// path. The tree of boxes is built on the host from the host-resident arrays (positions
// jittered, engine/double_points.h); one work-item per leaf walks it and tests its
// tetrahedra's candidates on the spot, keeping up to kHitRoom hits (the host walks again for a
// leaf with more); one work-item per hit then computes its polygon in full.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <utility>
#include <vector>

#include "engine/double_points.h"
#include "engine/resident.h"
#include "engine/resident_vars.h"
#include "engine/vp_set.h"
#include "kernels/double_points_signatures.h"

namespace hs {

template <class Path>
class DoublePointProgram {
 public:
  // `r` and `host` (the complex `r` was made from) outlive it.
  DoublePointProgram(Path& path, const ResidentVars<Path>& r, const ResidentComplex& host)
      : path_(path), r_(r), host_(host) {}

  // Every pair that meets, in (a, b) order, with its polygon; complete on return.
  void run(DoublePairs& out) {
    namespace K = kernels::double_points;
    using clock = std::chrono::steady_clock;
    constexpr hs_uint kHitRoom = 8;
    const auto t0 = clock::now();
    const hs_uint T = host_.num_tets();
    const std::vector<hs_float4> pos = jittered_positions(host_.position, host_.tets);
    const DoublePointIndex index = make_double_point_index(pos, host_.tets);
    const auto t1 = clock::now();
    out.tets = T;
    out.index_bytes = index.bytes();
    out.index_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    out.candidates = 0;
    out.polygons.clear();
    if (T == 0) return;
    path_.template build<K::dp_search>();
    Var<hs_float4> jittered, box, node_box;
    path_.resident(jittered, pos);
    path_.resident(box, index.box);
    path_.resident(node_box, index.node_box);
    const hs_uint L = double_point_leaves(T);
    std::vector<hs_uint> cand(L), nfound(L);
    std::vector<hs_int> ra(std::size_t{kHitRoom} * L), rb(std::size_t{kHitRoom} * L);
    Var<hs_uint> candidates, found;
    Var<hs_int> room_a, room_b;
    path_.output(candidates, cand);
    path_.output(found, nfound);
    path_.output(room_a, ra);
    path_.output(room_b, rb);
    launch<K::dp_search>(path_, VpSet{L, 64}, "dp_search",
                         {.T = T, .L = L, .tets = r_.tets, .pos = jittered, .box = box, .node_box = node_box,
                          .tree = index.tree, .capacity = kHitRoom, .candidates = candidates, .found = found,
                          .hit_a = room_a, .hit_b = room_b});
    path_.deliver(candidates, cand);
    path_.deliver(found, nfound);
    path_.deliver(room_a, ra);
    path_.deliver(room_b, rb);
    path_.wait();
    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
    for (hs_uint j = 0; j < L; ++j) {
      out.candidates += cand[j];
      if (nfound[j] <= kHitRoom) {
        for (hs_uint k = 0; k < nfound[j]; ++k) pairs.emplace_back(ra[kHitRoom * j + k], rb[kHitRoom * j + k]);
        continue;
      }
      search_double_pairs_of_leaf(j, index, pos, host_.tets, pairs);
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<hs_int> ha, hb;
    for (const auto& [a, b] : pairs) ha.push_back(a), hb.push_back(b);
    const auto P = static_cast<hs_uint>(ha.size());
    if (P > 0) polygons(P, ha, hb, jittered, out);
    out.search_ms = std::chrono::duration<double, std::milli>(clock::now() - t1).count();
  }

 private:
  template <class T>
  using Var = typename Path::template var<T>;

  void polygons(hs_uint P, const std::vector<hs_int>& ha, const std::vector<hs_int>& hb,
                const Var<hs_float4>& jittered, DoublePairs& out) {
    Var<hs_int> hit_a, hit_b;
    path_.resident(hit_a, ha);
    path_.resident(hit_b, hb);
    std::vector<hs_uchar> nh(P);
    std::vector<hs_float4> x(std::size_t{HS_DP_MAX_VERTICES} * P);
    std::vector<hs_int> k(std::size_t{HS_DP_MAX_VERTICES} * HS_DP_KEY_WORDS * P);
    Var<hs_uchar> hn;
    Var<hs_float4> xs;
    Var<hs_int> keys;
    path_.output(hn, nh);
    path_.output(xs, x);
    path_.output(keys, k);
    launch<kernels::double_points::dp_polygon>(path_, VpSet{P}, "dp_polygon",
                                               {.P = P, .owner = hit_a, .partner = hit_b, .tets = r_.tets,
                                                .pos = jittered, .nvert = hn, .xs = xs, .keys = keys});
    path_.deliver(hn, nh);
    path_.deliver(xs, x);
    path_.deliver(keys, k);
    path_.wait();
    out.polygons.resize(P);
    for (hs_uint i = 0; i < P; ++i) {
      DoublePolygon& p = out.polygons[i];
      p.a = ha[i];
      p.b = hb[i];
      for (hs_uint j = 0; j < nh[i]; ++j) {
        const std::size_t at = std::size_t{HS_DP_MAX_VERTICES} * i + j;
        p.x.push_back(x[at]);
        std::array<std::int32_t, HS_DP_KEY_WORDS> key{};
        for (int w = 0; w < HS_DP_KEY_WORDS; ++w) key[w] = k[at * HS_DP_KEY_WORDS + w];
        p.key.push_back(key);
      }
    }
  }

  Path& path_;
  const ResidentVars<Path>& r_;
  const ResidentComplex& host_;
};

}  // namespace hs
