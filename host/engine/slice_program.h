// The slicing program (docs/DESIGN.md, "Virtual processors"), written once for every path:
// each step is one launch of a kernel of kernels/slice.cl over its virtual-processor set, its
// arguments by name. The host culls blocks first (the front end, as on the Connection Machine)
// and passes the live ones, so no read-back sizes the classification; the one read-back inside
// a slice is the scan's totals (16 bytes), which size the outputs.
//   vertices:   s = n.x - d  (or the normal's heights, kept for a run of slices with one normal)
//   blocks:     classify and count, scan, compact  (the active set in tetrahedron order)
//   active:     polygons, triangles
//   surface vertices, four at a time: route (messages around edges by tnext), then finish
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include "engine/engine.h"
#include "engine/engine_internal.h"
#include "engine/live_blocks.h"
#include "engine/resident_vars.h"
#include "engine/surface.h"
#include "engine/vp_set.h"
#include "kernels/slice_signatures.h"

namespace hs {

template <class Path>
class SliceProgram {
 public:
  // Builds the program (a program that does not build throws, cl_path.h) and reserves the
  // per-slice variables over vertices, tetrahedra and blocks. `r` and `blocks` outlive it.
  // With vertex_owners, each slice also delivers Surface::vertex_owner.
  SliceProgram(Path& path, const ResidentVars<Path>& r, hs_uint vertices, hs_uint tets, hs_uint hue_bits,
               std::shared_ptr<LiveBlocks> blocks, bool vertex_owners = false)
      : path_(path),
        r_(r),
        V_(vertices),
        T_(tets),
        hue_bits_(hue_bits),
        vertex_owners_(vertex_owners),
        blocks_(std::move(blocks)) {
    path_.template build<kernels::slice::vertex_side>();
    path_.reserve(live_list_, scan_blocks(T_) + 1);
    path_.reserve(cases_, T_);
    path_.reserve(cut_mask_, sub_blocks(T_));
    path_.reserve(s_, V_);
    path_.reserve(height_, V_);
    path_.reserve(sub_range_, 2 * std::size_t{sub_blocks(T_)});
    path_.reserve(slot_of_, T_);
    path_.reserve(sums_, scan_blocks(T_) + 1);
    reserve_active(std::max<std::size_t>(1024, T_ / 8), std::max<std::size_t>(1024, T_ / 8));
  }

  // Slices by h into out (resized); returns what the slice touched. The caller wait()s.
  SliceTraffic run(const Hyperplane& h, Surface& out) {
    namespace K = kernels::slice;
    const hs_plane H = to_plane(h);
    const std::vector<hs_uint>* found = nullptr;
    path_.on_host("cull_blocks", [&] { found = &blocks_->find(H); });
    const std::vector<hs_uint>& live = *found;
    const auto L = static_cast<hs_uint>(live.size());
    path_.send(live_list_, live);
    const VpSet live_blocks{L, 64};
    // A run of slices with one normal (the interval index is built for it) keeps the normal's
    // heights n.x: no pass over every vertex, and the side values by a subtraction.
    const SidePlan sides = plan_sides(blocks_->used_index(), std::size_t(L) * kScanBlock, V_);
    const hs_uint use_heights = sides.heights ? 1u : 0u;
    if (sides.heights && !kept_.hold(H.n)) {
      hs_plane H0 = H;
      H0.d = 0.0f;
      launch<K::vertex_side>(path_, VpSet{V_}, "heights", {.V = V_, .pos = r_.pos, .H = H0, .s = height_});
      launch<K::height_range>(path_, VpSet{sub_blocks(T_)}, "heights",
                              {.nsub = sub_blocks(T_), .T = T_, .tets = r_.tets, .heights = height_,
                               .sub_range = sub_range_});
      kept_ = {H.n, true};
    }
    if (sides.vertex_pass)
      launch<K::vertex_side>(path_, VpSet{V_}, "vertex_side", {.V = V_, .pos = r_.pos, .H = H, .s = s_});
    launch<K::classify_count>(
        path_, live_blocks, "classify_count",
        {.T = T_, .nlive = L, .live_list = live_list_, .sub_box = r_.sub_box, .sub_range = sub_range_,
         .use_range = use_heights, .H = H, .at_positions = sides.at_positions ? 1u : 0u, .tets = r_.tets,
         .s = sides.heights ? height_ : s_, .shift = sides.heights ? H.d : 0.0f, .pos = r_.pos,
         .owner_mask = r_.owner, .cases = cases_, .cut_mask = cut_mask_, .sums = sums_});
    // Enumerate: scan the live blocks' counts, then read the totals to size the outputs.
    launch<K::block_scan>(path_, VpSet{1, 1}, "block_scan", {.nblocks = L, .sums = sums_});
    const hs_uint4 total = path_.read_one(sums_, L);
    const hs_uint A = total.y, tris = total.x, verts = total.z;
    const SliceTraffic traffic{blocks_->examined(), std::min<std::size_t>(std::size_t(L) * kScanBlock, T_),
                               total.w, A, verts, tris, V_, T_, sides.vertex_pass};
    reserve_active(A, verts);
    size_outputs(A, verts, tris, out);
    launch<K::compact>(path_, live_blocks, "compact",
                       {.T = T_, .block = kScanBlock, .nlive = L, .live_list = live_list_, .cut_mask = cut_mask_,
                        .cases = cases_, .owner_mask = r_.owner, .sums = sums_, .active = active_,
                        .active_tets = active_tets_, .slot_of = slot_of_});
    if (A > 0) {
      const VpSet active{A};
      launch<K::polygons>(path_, active, "polygons",
                          {.A = A, .active = active_, .tets = r_.tets, .pos = r_.pos, .heights = height_,
                           .use_heights = use_heights, .vertex_normal4 = r_.vn4, .H = H, .hue_mode = hue_bits_,
                           .glue = r_.glue, .slot_of = slot_of_, .ring = ring_, .normal4 = normal4_,
                           .vertex_owner = vertex_owner_, .out_pos = out_pos_, .out_normal = out_normal_,
                           .shade_aux = shade_aux_});
      // No ring holds a tetrahedron twice: A steps bound every walk.
      launch<K::route>(path_, VpSet{(verts + HS_ROUTE_LANES - 1) / HS_ROUTE_LANES, 64}, "route",
                       {.NV = verts, .A = A, .vertex_owner = vertex_owner_, .ring = ring_, .normal4 = normal4_,
                        .n = H.n, .hue_mode = hue_bits_, .max_ring = A, .edge_vertex = edge_vertex_,
                        .vertex_sum = vertex_sum_});
      launch<K::finish>(path_, VpSet{verts}, "finish",
                        {.NV = verts, .hue_mode = hue_bits_, .vertex_sum = vertex_sum_, .shade_aux = shade_aux_,
                         .out_normal = out_normal_, .out_rgba = out_rgba_});
      launch<K::triangles>(path_, active, "triangles",
                           {.A = A, .flip = H.flip, .active = active_, .edge_vertex = edge_vertex_,
                            .out_triangles = out_tri_, .out_triangle_tet = out_tri_tet_});
    }
    path_.deliver(active_tets_, out.active_tets);
    path_.deliver(out_pos_, out.position);
    path_.deliver(out_normal_, out.normal);
    path_.deliver(out_rgba_, out.rgba);
    path_.deliver(out_tri_, out.triangles);
    path_.deliver(out_tri_tet_, out.triangle_tet);
    if (vertex_owners_) path_.deliver(vertex_owner_, out.vertex_owner);
    return traffic;
  }

 private:
  template <class T>
  using Var = typename Path::template var<T>;

  void size_outputs(hs_uint A, hs_uint verts, hs_uint tris, Surface& out) {
    out.active_tets.resize(A);
    out.position.resize(verts);
    out.normal.resize(verts);
    out.rgba.resize(verts);
    out.triangles.resize(3 * std::size_t{tris});
    out.triangle_tet.resize(tris);
    path_.output(active_tets_, out.active_tets);
    path_.output(out_pos_, out.position);
    path_.output(out_normal_, out.normal);
    path_.output(out_rgba_, out.rgba);
    path_.output(out_tri_, out.triangles);
    path_.output(out_tri_tet_, out.triangle_tet);
    out.vertex_owner.resize(vertex_owners_ ? verts : 0);
    if (vertex_owners_) path_.output(vertex_owner_, out.vertex_owner);
  }
  void reserve_active(std::size_t active, std::size_t verts) {
    path_.reserve(active_, active);
    path_.reserve(ring_, active);
    // Written and read only where the hue is routed, or the shading exact; a placeholder otherwise.
    path_.reserve(normal4_, (hue_bits_ & HS_HUE_MODE_MASK) == HS_HUE_ROUTED ? active : 1);
    path_.reserve(edge_vertex_, 6 * active);
    path_.reserve(shade_aux_, (hue_bits_ & HS_SHADE_EXACT) ? verts : 1);
    path_.reserve(vertex_owner_, verts);
    path_.reserve(vertex_sum_, verts);
  }

  Path& path_;
  const ResidentVars<Path>& r_;
  const hs_uint V_, T_, hue_bits_;
  const bool vertex_owners_;
  std::shared_ptr<LiveBlocks> blocks_;  // culling runs on the host
  // Per-slice parallel variables over vertices, tetrahedra, blocks and active tetrahedra.
  // Side values; the heights n.x of normal kept_.n and each sub-block's range of them.
  Var<float> s_, height_, sub_range_;
  KeptHeights kept_;
  Var<hs_uchar> cases_;
  Var<hs_uint> cut_mask_, live_list_, vertex_owner_;
  Var<hs_int> slot_of_, edge_vertex_;
  Var<hs_uint4> sums_;
  Var<hs_active> active_;
  Var<hs_ring_slot> ring_;
  Var<hs_float4> normal4_, shade_aux_, vertex_sum_;
  // The surface: the caller's vectors, or buffers delivered into them.
  Var<hs_int> active_tets_, out_tri_tet_;
  Var<hs_float4> out_pos_, out_normal_;
  Var<hs_uint> out_rgba_, out_tri_;
};

}  // namespace hs
