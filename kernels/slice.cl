/* The slicing program: one cross-section of a resident tet complex per run of these kernels,
 * in this order (docs/DESIGN.md, "Virtual processors"). The host culls blocks of tetrahedra
 * first (hs_block_straddles) and passes the live ones in live_list. Each kernel is one step of
 * common/slice.h over a virtual-processor set; work-items past the set's size return at once,
 * since global sizes are padded to a multiple of the local size. The host launches each
 * kernel through the typed signature generated from this file (slice_signatures.h). */
#include "common/slice.h"

/* One work-item per vertex v < V. Reads pos[V]; writes s[v] = n.pos[v] - d.
 * Global size: V, padded. */
__kernel void vertex_side(const uint V, __global const float4* pos, const hs_plane H, __global float* s) {
  const uint v = get_global_id(0);
  if (v < V) s[v] = hs_vertex_side(pos[v], H.n, H.d);
}

/* One work-item per sub-block k < nsub of HS_SUB_BLOCK tetrahedra (of the T), once per kept
 * normal: hs_height_range. Reads tets and heights[V]; writes sub_range[2 k], sub_range[2 k + 1].
 * Global size: nsub, padded. */
__kernel void height_range(const uint nsub, const uint T, __global const int4* tets, __global const float* heights,
                           __global float* sub_range) {
  const uint k = get_global_id(0);
  if (k < nsub) hs_height_range(k, T, tets, heights, sub_range);
}

/* One work-item per live block i < nlive (block b = live_list[i]): hs_classify_block. Reads
 * sub_box (or, with use_range, sub_range), and of the tetrahedra of the block's straddling
 * sub-blocks tets, owner_mask and s[V]
 * with shift (the side values after vertex_side, shift 0, or the normal's heights, shift d)
 * or, with at_positions (small live sets), pos[V]; writes cases[t] of the tetrahedra of its
 * straddling sub-blocks, cut_mask[k] of every sub-block k of the block, and sums[i] =
 * (triangles, active tetrahedra, surface vertices, tetrahedra classified).
 * Global size: nlive, padded. */
__kernel void classify_count(const uint T, const uint nlive, __global const uint* live_list,
                             __global const float4* sub_box, __global const float* sub_range, const uint use_range,
                             const hs_plane H, const uint at_positions,
                             __global const int4* tets, __global const float* s, const float shift,
                             __global const float4* pos, __global const uchar* owner_mask, __global uchar* cases,
                             __global uint* cut_mask, __global uint4* sums) {
  const uint i = get_global_id(0);
  if (i < nlive) {
    const uint b = live_list[i];
    sums[i] = hs_classify_block(b * HS_SCAN_BLOCK, min(T, (b + 1) * HS_SCAN_BLOCK), sub_box, sub_range, use_range, H,
                                at_positions, tets, s,
                                shift, pos, owner_mask, cases, cut_mask);
  }
}

/* One work-item in all: exclusive scan of sums[0..nblocks) in place (here: the live blocks),
 * totals in sums[nblocks]. Global size: 1. */
__kernel void block_scan(const uint nblocks, __global uint4* sums) {
  if (get_global_id(0) == 0) hs_scan_blocks(nblocks, sums);
}

/* One work-item per live block i < nlive. Reads the cut masks of its sub-blocks, and cases and
 * owner_mask of its cut tetrahedra, and sums[i]; writes the slots
 * of its active tetrahedra in order: active[slot] (tetrahedron, case and owned edges, first
 * triangle and surface vertex), active_tets[slot], slot_of[t]. Global size: nlive, padded. */
__kernel void compact(const uint T, const uint block, const uint nlive, __global const uint* live_list,
                      __global const uint* cut_mask, __global const uchar* cases, __global const uchar* owner_mask,
                      __global const uint4* sums, __global hs_active* active, __global int* active_tets,
                      __global int* slot_of) {
  const uint i = get_global_id(0);
  if (i < nlive) {
    const uint b = live_list[i];
    hs_compact_block(b * block, min(T, (b + 1) * block), sums[i], cut_mask, cases, owner_mask, active, active_tets,
                     slot_of);
  }
}

/* One work-item per active slot i < A. Reads active[i], and of the resident complex the
 * tetrahedron, its positions (and heights, with use_heights), (paper's hue, exact shading)
 * vertex 4-normals, its gluings and its neighbours' slot_of; writes ring[i] (its polygon
 * normal and its gluings re-addressed to slots: the slice's routing addresses), normal4[i]
 * (routed hue only), and for each crossed edge it owns the surface vertex's owner
 * (vertex_owner), position, angle (paper's hue, in out_normal's w) and exact-normal direction
 * (shade_aux). Global size: A, padded. */
__kernel void polygons(const uint A, __global const hs_active* active, __global const int4* tets,
                       __global const float4* pos, __global const float* heights, const uint use_heights,
                       __global const float4* vertex_normal4, const hs_plane H, const uint hue_mode,
                       __global const uint* glue, __global const int* slot_of, __global hs_ring_slot* ring,
                       __global float4* normal4, __global uint* vertex_owner, __global float4* out_pos,
                       __global float4* out_normal, __global float4* shade_aux) {
  const uint i = get_global_id(0);
  if (i < A) {
    hs_polygon_prefetch(i, A, active, tets, glue, pos, heights, use_heights, vertex_normal4,
                        hs_reads_vertex_normal4(hue_mode), slot_of);
    const hs_active rec = active[i];
    hs_polygon(i, rec, tets, pos, heights, use_heights, vertex_normal4, H, hue_mode, ring, normal4, vertex_owner,
               out_pos, out_normal, shade_aux);
    hs_readdress(i, rec.tet, rec.code & 15u, glue, slot_of, ring);
  }
}

/* One work-item per group i of HS_ROUTE_LANES consecutive surface vertices of the NV: the
 * router's walks (hs_route). Reads only the slice's compact arrays: vertex_owner, ring (the
 * rings, on the A slots), normal4 (routed hue); writes edge_vertex of every slot on the rings
 * and the group's vertex_sum (summed polygon normals; the routed angle's cosine with H's normal
 * n). max_ring bounds every walk (A). Global size: ceil(NV / HS_ROUTE_LANES), padded. */
__kernel void route(const uint NV, const uint A, __global const uint* vertex_owner, __global const hs_ring_slot* ring,
                    __global const float4* normal4, const float4 n, const uint hue_mode, const uint max_ring,
                    __global int* edge_vertex, __global float4* vertex_sum) {
  const uint first = get_global_id(0) * HS_ROUTE_LANES;
  if (first < NV)
    hs_route(first, min(NV, first + HS_ROUTE_LANES), A, vertex_owner, ring, normal4, n, hue_mode, max_ring,
             edge_vertex, vertex_sum);
}

/* One work-item per surface vertex v < NV: its finishing (hs_finish_vertex). Reads
 * vertex_sum, shade_aux (exact shading) and out_normal's w (the paper's hue); writes
 * out_normal[v] and out_rgba[v]. Global size: NV, padded. */
__kernel void finish(const uint NV, const uint hue_mode, __global const float4* vertex_sum,
                     __global const float4* shade_aux, __global float4* out_normal, __global uint* out_rgba) {
  const uint v = get_global_id(0);
  if (v < NV)
    hs_finish_vertex(v, hue_mode, (__global const float*)vertex_sum, (__global const float*)shade_aux,
                     (__global float*)out_normal, out_rgba);
}

/* One work-item per active slot i < A. Reads active[i] and edge_vertex; writes its triangles'
 * surface vertex ids and source tetrahedra. Global size: A, padded. */
__kernel void triangles(const uint A, const uint flip, __global const hs_active* active,
                        __global const int* edge_vertex, __global uint* out_triangles,
                        __global int* out_triangle_tet) {
  const uint i = get_global_id(0);
  if (i < A) hs_triangles(i, flip, active, edge_vertex, out_triangles, out_triangle_tet);
}
