/* One slice of a tet complex by the hyperplane n.x = d, step by step (docs/DESIGN.md,
 * "Cross-sections" and "Virtual processors"). Every step is a function over one virtual
 * processor (a vertex, a tetrahedron, an active tetrahedron or a block of tetrahedra), called
 * by the kernels of kernels/slice.cl, which both paths run: the OpenCL path on the device, the
 * sequential path compiled as C++ (host/engine/slice_program.h launches them, once for both).
 *
 * Conventions:
 *  - s(v) = n.x(v) - d; a vertex is "above or on" (state 1) when s >= 0; case index and edge
 *    numbering as in common/tables.h.
 *  - An edge point is x_a + (x_b - x_a) s_a / (s_a - s_b) with a, b ordered by global vertex
 *    id, so every tetrahedron around the edge computes the same bits.
 *  - Triangles follow the tetrahedron's orientation, so a consistently oriented complex gives
 *    a consistently oriented surface.
 *  - Each edge has one owner: the first (tetrahedron, local edge) of its ring in tetrahedron
 *    order (owner_mask bit e of tetrahedron t, stored in the complex file). The owner of a
 *    crossed edge sends its message round the ring, addressed by tnext over the slice's ring
 *    records (step 5): it gathers polygon normals and tetrahedron 4-normals, names the
 *    surface vertex and tells every tetrahedron of the ring its id.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_SLICE_H
#define HS_KERNELS_COMMON_SLICE_H

#include "common/colour.h"
#include "common/plane.h"
#include "common/ring.h"
#include "common/shade.h"
#include "common/tables.h"
#include "common/vec4.h"

/* Tetrahedra per block of the culling and of the enumeration scan: a compile-time power of two,
 * so that a work-item finds its block with a shift. */
#define HS_SCAN_BLOCK 256u
/* Tetrahedra per sub-block: the classification skips a live block's sub-blocks whose boxes lie
 * on one side of H (a divisor of HS_SCAN_BLOCK). */
#define HS_SUB_BLOCK 32u

/* An active tetrahedron as the slice's compact arrays hold it (compaction writes it; the
 * polygon, router and triangle steps read it instead of the resident per-tetrahedron arrays,
 * which an active set touches only sparsely). 16 bytes on both sides (host/engine/kernel_abi.h). */
typedef struct {
  hs_int tet;
  hs_uint code;           /* case index | owned crossed edges << 4 */
  hs_uint first_triangle; /* its first triangle in the surface */
  hs_uint first_vertex;   /* the surface vertex of its first owned crossed edge */
} hs_active;

/* What a ring walk reads at each step, in one record (half a cache line): the gluings of an
 * active tetrahedron re-addressed to slots (hs_readdress) and its polygon normal. These are
 * the slice's routing addresses: built for its active set only, so the resident complex holds
 * none (docs/DESIGN.md, "Message routing"). 32 bytes. */
typedef struct {
  hs_uint glue[4];
  HS_ALIGN16 hs_float4 normal;
} hs_ring_slot;
#define HS_RING_SLOT_WORDS 8u

/* ---- Step 1, one virtual processor per vertex: its signed value. Adding +0 turns a -0
 * into +0, so that the sign bit alone tells "above or on" (s >= 0) from "below". ---- */
HS_INLINE float hs_vertex_side(hs_float4 x, hs_float4 n, float d) { return (hs_dot4(n, x) - d) + 0.0f; }

/* The side value from a vertex's height h = n.x (hs_vertex_side with d = 0): the same bits as
 * hs_vertex_side(x, n, d), since adding +0 changes only a -0 and (h - d) + 0 then rounds as
 * (n.x - d) + 0 does. A run of slices with one normal computes the heights once. */
HS_INLINE float hs_side_of_height(float h, float d) { return (h - d) + 0.0f; }

/* The state bit of a side value s: 1 when s >= 0 (sign bit clear). Integer work rather than a
 * float compare and select, which PoCL's vectorizer turns into code four times slower. */
HS_INLINE hs_uint hs_state_of(float s) { return (HS_AS_UINT(s) >> 31) ^ 1u; }

/* The state bit of vertex v, its side value being (a[v] - shift) + 0 where a holds the side
 * values themselves (shift 0: unchanged) or the heights (shift d). */
HS_INLINE hs_uint hs_state(HS_GLOBAL const float* a, hs_int v, float shift) {
  return hs_state_of(hs_side_of_height(a[v], shift));
}

/* ---- Step 2, one per tetrahedron: the case index of vertices a, b, c, d (labels 0..3).
 * A macro, expanded in the kernel's body: measured on PoCL 3.1, a helper function doing the
 * four gathers runs 4x slower than the same gathers written in the kernel. ---- */
/* The same case index from the positions, the side values computed on the spot (bit for bit
 * those of hs_vertex_side): no pass over every vertex before the live blocks are known. */
HS_INLINE hs_uint hs_case_of(hs_int4 v, HS_GLOBAL const hs_float4* pos, hs_float4 n, float d) {
  const float s0 = hs_vertex_side(pos[v.x], n, d), s1 = hs_vertex_side(pos[v.y], n, d);
  const float s2 = hs_vertex_side(pos[v.z], n, d), s3 = hs_vertex_side(pos[v.w], n, d);
  return hs_state_of(s0) | (hs_state_of(s1) << 1) | (hs_state_of(s2) << 2) | (hs_state_of(s3) << 3);
}

#define HS_CASE_INDEX(s, shift, a, b, c, d)                                                  \
  (hs_state((s), (a), (shift)) | (hs_state((s), (b), (shift)) << 1) | (hs_state((s), (c), (shift)) << 2) | \
   (hs_state((s), (d), (shift)) << 3))

/* ---- Culling, one per block of tetrahedra: a block whose vertices' bounding box lies
 * wholly on one side of H (with a margin far above float rounding of s) holds no active
 * tetrahedron, so classify, count and compact skip it. Blocks are consecutive tetrahedra of
 * a spatially ordered mesh, so most of them are skipped. ---- */
HS_INLINE hs_uint hs_block_straddles(hs_float4 lo, hs_float4 hi, hs_float4 n, float d) {
  const hs_float4 c = (lo + hi) * 0.5f, e = (hi - lo) * 0.5f;
  const float r = HS_FABS(n.x) * e.x + HS_FABS(n.y) * e.y + HS_FABS(n.z) * e.z + HS_FABS(n.w) * e.w;
  const float m = hs_dot4(n, c) - d;
  const float margin = 1e-5f * (HS_FABS(m) + HS_FABS(d) + r) + 1e-30f;
  return (m - r > margin || m + r < -margin) ? 0u : 1u;
}

/* ---- Step 1b, one per sub-block k of HS_SUB_BLOCK tetrahedra (of the T), once per kept
 * normal: the lowest and highest height of its tetrahedra's vertices, sub_range[2 k] and
 * sub_range[2 k + 1]. A vertex's state is monotone in its height (h - d rounds monotonically),
 * so a sub-block whose lowest and highest heights have one state holds no cut tetrahedron:
 * the exact test, where the box's is a bound (loose for an oblique normal, the box's extent
 * along it summing its four half-widths). ---- */
HS_INLINE void hs_height_range(hs_uint k, hs_uint T, HS_GLOBAL const hs_int4* tets, HS_GLOBAL const float* heights,
                               HS_GLOBAL float* sub_range) {
  const hs_uint first = k * HS_SUB_BLOCK, end = first + HS_SUB_BLOCK < T ? first + HS_SUB_BLOCK : T;
  float lo = heights[tets[first].x], hi = lo;
  for (hs_uint t = first; t < end; ++t) {
    const hs_int4 v = tets[t];
    const float a = heights[v.x], b = heights[v.y], c = heights[v.z], d = heights[v.w];
    lo = HS_FMIN(lo, HS_FMIN(HS_FMIN(a, b), HS_FMIN(c, d)));
    hi = HS_FMAX(hi, HS_FMAX(HS_FMAX(a, b), HS_FMAX(c, d)));
  }
  sub_range[2u * k] = lo;
  sub_range[2u * k + 1u] = hi;
}

/* Whether heights lo <= hi have one state for offset d: no tetrahedron between them is cut. */
HS_INLINE hs_uint hs_range_one_side(float lo, float hi, float d) {
  return hs_state_of(hs_side_of_height(lo, d)) == hs_state_of(hs_side_of_height(hi, d)) ? 1u : 0u;
}

/* ---- Steps 2 and 3a, one per live block of tetrahedra [first, end): the case index of each
 * tetrahedron of its straddling sub-blocks (cases[t]), which of them are cut (bit t - 32 k of
 * cut_mask[k] for sub-block k), and the block's counts: x triangles, y active tetrahedra, z
 * surface vertices (owned crossed edges), w tetrahedra classified. A sub-block whose box lies
 * wholly on one side of H (with use_range, whose heights' range sub_range has one state) is not
 * classified: its cut mask is 0 and its cases are not written. The side values come from s
 * with shift (the pass over every vertex: shift 0; the heights of the normal: shift d) or, with
 * at_positions, from the positions on the spot (the same bits: hs_case_of). ---- */
HS_INLINE hs_uint4 hs_classify_block(hs_uint first, hs_uint end, HS_GLOBAL const hs_float4* sub_box,
                                     HS_GLOBAL const float* sub_range, hs_uint use_range, hs_plane H,
                                     hs_uint at_positions, HS_GLOBAL const hs_int4* tets, HS_GLOBAL const float* s,
                                     float shift, HS_GLOBAL const hs_float4* pos,
                                     HS_GLOBAL const hs_uchar* owner_mask, HS_GLOBAL hs_uchar* cases,
                                     HS_GLOBAL hs_uint* cut_mask) {
  hs_uint tri = 0u, act = 0u, vert = 0u, seen = 0u;
  for (hs_uint sb = first; sb < end; sb += HS_SUB_BLOCK) {
    const hs_uint se = sb + HS_SUB_BLOCK < end ? sb + HS_SUB_BLOCK : end;
    const hs_uint k = sb / HS_SUB_BLOCK;
    if (use_range ? hs_range_one_side(sub_range[2u * k], sub_range[2u * k + 1u], H.d)
                  : !hs_block_straddles(sub_box[2u * k], sub_box[2u * k + 1u], H.n, H.d)) {
      cut_mask[k] = 0u;
      continue;
    }
    seen += se - sb;
    hs_uint cut = 0u;
    for (hs_uint t = sb; t < se; ++t) {
      const hs_int4 v = tets[t];
      const hs_uint c = at_positions ? hs_case_of(v, pos, H.n, H.d) : HS_CASE_INDEX(s, shift, v.x, v.y, v.z, v.w);
      cases[t] = (hs_uchar)c;
      /* Branch-free: whether a tetrahedron is cut is a coin toss to the branch predictor. */
      const hs_uint is_cut = HS_CASE_TRIANGLES[c] ? 1u : 0u;
      tri += HS_CASE_TRIANGLES[c];
      act += is_cut;
      cut |= is_cut << (t - sb);
      vert += hs_popcount6(HS_CASE_CROSSED[c] & owner_mask[t]);
    }
    cut_mask[k] = cut;
  }
  hs_uint4 r;
  r.x = tri; r.y = act; r.z = vert; r.w = seen;
  return r;
}

/* ---- Step 3, enumeration by scan over the live blocks. ---- */
/* Exclusive scan of the block counts in place; the totals land in sums[nblocks]. */
HS_INLINE void hs_scan_blocks(hs_uint nblocks, HS_GLOBAL hs_uint4* sums) {
  hs_uint4 run;
  run.x = 0u; run.y = 0u; run.z = 0u; run.w = 0u;
  for (hs_uint b = 0u; b <= nblocks; ++b) {
    const hs_uint4 c = b < nblocks ? sums[b] : run;
    sums[b] = run;
    if (b < nblocks) { run.x += c.x; run.y += c.y; run.z += c.z; run.w += c.w; }
  }
}

/* Slots of the block's active tetrahedra, in tetrahedron order: active[slot] (the record the
 * later steps read instead of the resident per-tetrahedron arrays), active_tets[slot] = t,
 * slot_of[t] = slot. */
HS_INLINE void hs_compact_block(hs_uint first, hs_uint end, hs_uint4 base, HS_GLOBAL const hs_uint* cut_mask,
                                HS_GLOBAL const hs_uchar* cases, HS_GLOBAL const hs_uchar* owner_mask,
                                HS_GLOBAL hs_active* active, HS_GLOBAL hs_int* active_tets,
                                HS_GLOBAL hs_int* slot_of) {
  hs_uint tri = base.x, slot = base.y, vert = base.z;
  /* The cut tetrahedra by the set bits of each sub-block's cut mask, lowest first: no test at
   * every tetrahedron (whether one is cut is a coin toss to the branch predictor), and
   * writing at every tetrahedron while advancing only at cut ones was measured slower. */
  for (hs_uint sb = first; sb < end; sb += HS_SUB_BLOCK) {
    for (hs_uint rest = cut_mask[sb / HS_SUB_BLOCK]; rest != 0u; rest &= rest - 1u) {
      const hs_uint t = sb + hs_lowest_bit(rest);
      const hs_uint c = cases[t];
      const hs_uint owned = HS_CASE_CROSSED[c] & owner_mask[t];
      hs_active r;
      r.tet = (hs_int)t;
      r.code = c | (owned << 4);
      r.first_triangle = tri;
      r.first_vertex = vert;
      active[slot] = r;
      active_tets[slot] = (hs_int)t;
      slot_of[t] = (hs_int)slot;
      tri += HS_CASE_TRIANGLES[c];
      vert += hs_popcount6(owned);
      ++slot;
    }
  }
}

/* ---- Step 4, one per active tetrahedron: the polygon's normal (area-weighted, in H's
 * coordinates) and its gluings re-addressed to the active set, side by side in ring[slot] so
 * that each step of a ring walk reads one record; the tetrahedron's 4-normal (routed hue
 * only); and, for each crossed edge it owns, the surface vertex's owner (vertex_owner[vertex]
 * = slot << 3 | edge, where the router starts), its position, and what of its shading needs
 * the edge's vertices (the paper's angle, the exact normal's direction), computed here where
 * the vertices are loaded anyway. ---- */

/* ring[slot].glue[f] = the gluing word of facet f with the neighbour's slot in place of its
 * tetrahedron, for every facet that holds a crossed edge (its neighbour is then active: every
 * tetrahedron around a crossed edge is cut); HS_GLUE_BOUNDARY for the others, which no ring
 * walk crosses (a walk around a crossed edge crosses only facets that hold it). */
HS_INLINE void hs_readdress(hs_uint slot, hs_int t, hs_uint c, HS_GLOBAL const hs_uint* glue,
                            HS_GLOBAL const hs_int* slot_of, HS_GLOBAL hs_ring_slot* ring) {
  for (hs_uint f = 0u; f < 4u; ++f) {
    const hs_uint others = 15u & ~(1u << f), states = c & others;
    const hs_uint word = glue[4u * (hs_uint)t + f];
    hs_uint out = HS_GLUE_BOUNDARY;
    if (states != 0u && states != others && word != HS_GLUE_BOUNDARY)
      out = ((hs_uint)slot_of[word >> 5] << 5) | (word & 31u);
    ring[slot].glue[f] = out;
  }
}

/* Whether a slice with these hue bits reads the vertex 4-normals (the paper's hue, the exact
 * shading). */
HS_INLINE hs_uint hs_reads_vertex_normal4(hs_uint hue_mode) {
  return ((hue_mode & HS_HUE_MODE_MASK) == HS_HUE_VERTEX || (hue_mode & HS_SHADE_EXACT)) ? 1u : 0u;
}

/* Prefetch for the polygon step of slot i (one per active slot, before hs_polygon): what
 * slot i + HS_AHEAD_FAR will gather first (its tetrahedron and gluings), and what slot
 * i + HS_AHEAD_NEAR gathers next, now that the far prefetch has brought its tetrahedron and
 * gluings in: its vertices' positions, heights (use_heights) and 4-normals (use_normal4), and
 * its neighbours' slots. Active tetrahedra are a sparse subset of the resident arrays, so
 * each of these gathers is a cache miss the hardware's prefetcher cannot predict; issued
 * ahead, several are in flight while slot i computes (measured: polygons 9.5 -> 7.2 ms
 * sequential, 3.9 -> 2.9 ms OpenCL at 800k, w = 2.9). */
#define HS_AHEAD_FAR 16u
#define HS_AHEAD_NEAR 8u
HS_ALWAYS_INLINE void hs_polygon_prefetch(hs_uint i, hs_uint A, HS_GLOBAL const hs_active* active,
                                          HS_GLOBAL const hs_int4* tets, HS_GLOBAL const hs_uint* glue,
                                          HS_GLOBAL const hs_float4* pos, HS_GLOBAL const float* heights,
                                          hs_uint use_heights, HS_GLOBAL const hs_float4* vertex_normal4,
                                          hs_uint use_normal4, HS_GLOBAL const hs_int* slot_of) {
  if (i + HS_AHEAD_FAR < A) {
    const hs_int t = active[i + HS_AHEAD_FAR].tet;
    HS_PREFETCH(tets + t);
    HS_PREFETCH(glue + 4u * (hs_uint)t);
  }
  if (i + HS_AHEAD_NEAR < A) {
    const hs_int t = active[i + HS_AHEAD_NEAR].tet;
    for (hs_uint f = 0u; f < 4u; ++f) {
      const hs_uint word = glue[4u * (hs_uint)t + f];
      if (word != HS_GLUE_BOUNDARY) HS_PREFETCH(slot_of + (word >> 5));
    }
    const hs_int4 v = tets[t];
    HS_PREFETCH(pos + v.x);
    HS_PREFETCH(pos + v.y);
    HS_PREFETCH(pos + v.z);
    HS_PREFETCH(pos + v.w);
    if (use_heights) {
      HS_PREFETCH(heights + v.x);
      HS_PREFETCH(heights + v.y);
      HS_PREFETCH(heights + v.z);
      HS_PREFETCH(heights + v.w);
    }
    if (use_normal4) {
      HS_PREFETCH(vertex_normal4 + v.x);
      HS_PREFETCH(vertex_normal4 + v.y);
      HS_PREFETCH(vertex_normal4 + v.z);
      HS_PREFETCH(vertex_normal4 + v.w);
    }
  }
}

HS_INLINE void hs_polygon(hs_uint slot, hs_active rec, HS_GLOBAL const hs_int4* tets, HS_GLOBAL const hs_float4* pos,
                          HS_GLOBAL const float* heights, hs_uint use_heights,
                          HS_GLOBAL const hs_float4* vertex_normal4, hs_plane H, hs_uint hue_mode,
                          HS_GLOBAL hs_ring_slot* ring, HS_GLOBAL hs_float4* normal4, HS_GLOBAL hs_uint* vertex_owner,
                          HS_GLOBAL hs_float4* out_pos, HS_GLOBAL hs_float4* out_normal,
                          HS_GLOBAL hs_float4* shade_aux) {
  const hs_uint c = rec.code & 15u, owned = rec.code >> 4;
  const hs_int4 v = tets[rec.tet];
  /* The four vertices once (not twice per crossed edge). */
  const hs_float4 x[4] = {pos[v.x], pos[v.y], pos[v.z], pos[v.w]};
  /* The side values from the normal's heights where they are kept (gathers instead of four
   * dot products; the same bits). */
  float sv[4];
  if (use_heights) {
    sv[0] = hs_side_of_height(heights[v.x], H.d);
    sv[1] = hs_side_of_height(heights[v.y], H.d);
    sv[2] = hs_side_of_height(heights[v.z], H.d);
    sv[3] = hs_side_of_height(heights[v.w], H.d);
  } else {
    sv[0] = hs_vertex_side(x[0], H.n, H.d);
    sv[1] = hs_vertex_side(x[1], H.n, H.d);
    sv[2] = hs_vertex_side(x[2], H.n, H.d);
    sv[3] = hs_vertex_side(x[3], H.n, H.d);
  }
  /* Only the crossed edges' points, listed per case: a loop over all six edges testing each
   * was one unpredictable branch per edge. */
  hs_float4 q[6];
  const hs_uint ncrossed = HS_CASE_NCROSSED[c];
  for (hs_uint k = 0u; k < ncrossed; ++k) {
    const hs_uint e = HS_CASE_CROSSED_LIST[c][k];
    q[e] = hs_in_plane(hs_edge_point_of(v, e, x, sv), H);
  }
  hs_float4 sum = HS_F4(0.0f, 0.0f, 0.0f, 0.0f);
  for (hs_uint k = 0u; k < HS_CASE_TRIANGLES[c]; ++k) {
    const hs_float4 q0 = q[HS_CASE_EDGES[c][3u * k]];
    const hs_float4 q1 = q[HS_CASE_EDGES[c][3u * k + 1u + H.flip]];
    const hs_float4 q2 = q[HS_CASE_EDGES[c][3u * k + 2u - H.flip]];
    sum = sum + hs_cross3(q1 - q0, q2 - q0);
  }
  ring[slot].normal = sum;
  /* The tetrahedron's 4-normal only where the hue is routed: the paper's mode reads the vertex
   * 4-normals instead. */
  const hs_uint mode = hue_mode & HS_HUE_MODE_MASK;
  if (mode == HS_HUE_ROUTED) normal4[slot] = hs_tet_normal4(x[0], x[1], x[2], x[3]);
  hs_uint vid = rec.first_vertex;
  for (hs_uint rest = owned; rest != 0u; rest &= rest - 1u) {
    const hs_uint e = hs_lowest_bit(rest);
    vertex_owner[vid] = (slot << 3) | e;
    out_pos[vid] = q[e];
    if (mode == HS_HUE_VERTEX || (hue_mode & HS_SHADE_EXACT)) {
      const hs_edge_cut cut = hs_edge_cut_of(v, e, sv);
      if (mode == HS_HUE_VERTEX) {
        const float theta = hs_shown_angle(hs_vertex_angle(cut, vertex_normal4, H.n, hue_mode & HS_HUE_FOLD), hue_mode);
        out_normal[vid] = HS_F4(0.0f, 0.0f, 0.0f, theta);
      }
      if (hue_mode & HS_SHADE_EXACT) shade_aux[vid] = hs_exact_direction(cut, vertex_normal4, H, hue_mode & HS_HUE_FOLD);
    }
    ++vid;
  }
}

/* ---- Step 5, one per group of HS_ROUTE_LANES consecutive surface vertices: the router. For
 * each surface vertex (a crossed edge, named by its owner in vertex_owner), the message walks
 * the edge's ring with tnext (common/ring.h) over the ring records of step 4, at most
 * max_ring steps (the active slots: no ring holds a tetrahedron twice, so no walk is ever cut
 * short), summing the polygon normals (and 4-normals, routed hue) of the tetrahedra it passes,
 * turned to the owner's orientation, and leaving the surface vertex id with each of them
 * (edge_vertex[6 slot + local edge]); at the end it leaves the sums for the vertex's finishing
 * (step 5b): vertex_sum = (summed polygon normal, and in w the cosine of the routed angle with
 * H's normal, hs_routed_cosine). The group's walks advance in lockstep, one step of each in
 * turn, so that the loads of several walks are in flight together: a walk is a chain of
 * dependent loads, and one walk after another left the processor waiting on each (measured:
 * most of the router's time was the wait for the next ring record). Each walk visits and sums
 * exactly as it would alone. Before its walks a group prefetches what the walks of the groups
 * after it will read (hs_route_prefetch; A is the number of active slots). ---- */
#define HS_ROUTE_LANES 4u
/* Prefetch for the router's group of owners at slots lo..hi: the ring records, 4-normals
 * (routed hue) and edge-vertex rows of slots lo + HS_ROUTE_AHEAD .. hi + HS_ROUTE_AHEAD of the
 * A. Owners come in slot order and a ring's other slots lie mostly a little after its owner
 * (its first tetrahedron): half of the rings of a plate-4 slice span under 30 slots, 90 % under
 * 700. So the walks read these arrays as a stream that moves forward with the owners, but in a
 * jumbled order that the hardware's prefetcher does not follow, and this VM's last-level
 * cache holds only a few MiB: each record's first touch was a miss to memory. Brought in a
 * stream ahead of the walks (measured: route 3.8 -> 3.2 ms OpenCL, 7.1 -> 5.9 sequential at
 * 800k, w = 2.9; 128, 512 and 1024 slots ahead were no better). */
#define HS_ROUTE_AHEAD 256u
HS_ALWAYS_INLINE void hs_route_prefetch(hs_uint lo, hs_uint hi, hs_uint A, HS_GLOBAL const hs_ring_slot* ring,
                                        HS_GLOBAL const hs_float4* normal4, hs_uint routed,
                                        HS_GLOBAL const hs_int* edge_vertex) {
  lo += HS_ROUTE_AHEAD;
  hi += HS_ROUTE_AHEAD;
  if (hi >= A) hi = A - 1u;
  if (lo > hi) return;
  for (hs_uint p = lo & ~1u; p <= hi; p += 2u) HS_PREFETCH(ring + p);
  if (routed)
    for (hs_uint p = lo & ~3u; p <= hi; p += 4u) HS_PREFETCH(normal4 + p);
  for (hs_uint b = (6u * lo) & ~15u; b <= 6u * hi + 5u; b += 16u) HS_PREFETCH(edge_vertex + b);
}
HS_INLINE void hs_route(hs_uint first, hs_uint end, hs_uint A, HS_GLOBAL const hs_uint* vertex_owner,
                        HS_GLOBAL const hs_ring_slot* ring, HS_GLOBAL const hs_float4* normal4, hs_float4 normal,
                        hs_uint hue_mode, hs_uint max_ring, HS_GLOBAL hs_int* edge_vertex,
                        HS_GLOBAL hs_float4* vertex_sum) {
  const hs_uint routed = (hue_mode & HS_HUE_MODE_MASK) == HS_HUE_ROUTED;
  /* The gluing words sit at the head of each 8-word ring record. */
  HS_GLOBAL const hs_uint* words = (HS_GLOBAL const hs_uint*)ring;
  hs_ring_walk w[HS_ROUTE_LANES];
  hs_float4 sum_n[HS_ROUTE_LANES], sum_n4[HS_ROUTE_LANES];
  const hs_uint n = end - first;
  hs_uint alive = 0u;
  for (hs_uint j = 0u; j < HS_ROUTE_LANES; ++j) {
    sum_n[j] = HS_F4(0.0f, 0.0f, 0.0f, 0.0f);
    sum_n4[j] = HS_F4(0.0f, 0.0f, 0.0f, 0.0f);
    const hs_uint owner = j < n ? vertex_owner[first + j] : 0u;
    w[j] = hs_ring_begin((hs_int)(owner >> 3), owner & 7u);
    if (j < n) alive |= 1u << j;
  }
  hs_route_prefetch(vertex_owner[first] >> 3, vertex_owner[end - 1u] >> 3, A, ring, normal4, routed, edge_vertex);
  for (hs_uint step = 0u; step < max_ring && alive != 0u; ++step) {
    for (hs_uint j = 0u; j < HS_ROUTE_LANES; ++j) {
      if (!((alive >> j) & 1u)) continue;
      const hs_int u = w[j].tet;
      /* Aligned with the owner's orientation before summing (w.sign is -1 only past an odd
       * number of orientation-reversing gluings, which orientable complexes do not have). */
      sum_n[j] = sum_n[j] + ring[u].normal * w[j].sign;
      if (routed) sum_n4[j] = sum_n4[j] + normal4[u] * w[j].sign;
      edge_vertex[6 * u + hs_ring_edge(&w[j])] = (hs_int)(first + j);
      if (!hs_ring_step_in(&w[j], words, HS_RING_SLOT_WORDS)) alive &= ~(1u << j);
    }
  }
  for (hs_uint j = 0u; j < n; ++j) {
    const hs_float4 sum = sum_n[j];
    vertex_sum[first + j] = HS_F4(sum.x, sum.y, sum.z, routed ? hs_routed_cosine(sum_n4[j], normal) : 0.0f);
  }
}

/* ---- Step 5b, one per surface vertex: its finishing (common/shade.h) from the router's
 * vertex_sum (float4 arrays read as floats, 4 per vertex): the unit shading normal with the
 * orientation angle in w, and its colour: the router's angle where the hue is routed, else
 * the paper's, which the polygon step left in out_normal's w. A step of its own, apart from
 * the router's messages, and in scalars: straight-line arithmetic over consecutive vertices,
 * which a compiler can turn into vector code, where inside the messages' loop it could not. LLVM's loop vectorizer, which
 * PoCL runs over a work-group's work-items, takes no float4 operation (nor a load from a
 * struct argument that it cannot hoist): hence floats throughout (measured at 800k, w = 2.9:
 * the finishing 0.85 -> 0.55 ms on the OpenCL path, in 16-wide vector code). ---- */
HS_INLINE void hs_finish_vertex(hs_uint vid, hs_uint hue_mode, HS_GLOBAL const float* vertex_sum,
                                HS_GLOBAL const float* shade_aux, HS_GLOBAL float* out_normal,
                                HS_GLOBAL hs_uint* out_rgba) {
  const hs_uint routed = (hue_mode & HS_HUE_MODE_MASK) == HS_HUE_ROUTED, i = 4u * vid;
  const float theta = routed ? hs_shown_angle(hs_routed_angle(vertex_sum[i + 3u]), hue_mode) : out_normal[i + 3u];
  float x = vertex_sum[i], y = vertex_sum[i + 1u], z = vertex_sum[i + 2u];
  hs_shading_normal(&x, &y, &z);
  if (hue_mode & HS_SHADE_EXACT)
    hs_exact_blend(&x, &y, &z, shade_aux[i], shade_aux[i + 1u], shade_aux[i + 2u], shade_aux[i + 3u]);
  out_normal[i] = x;
  out_normal[i + 1u] = y;
  out_normal[i + 2u] = z;
  out_normal[i + 3u] = theta;
  out_rgba[vid] = hs_angle_rgba(theta);
}

/* ---- Step 6, one per active tetrahedron: its triangles as surface vertex ids. Straight-line
 * code (the record read as four words, the case's triangles from one table word, the second
 * triangle's stores under a condition) in place of loops over the case's triangles and
 * corners: measured 0.50 -> 0.35 ms on PoCL at 800k, w = 2.9, sequential even. PoCL keeps it
 * scalar; the straight line is the gain. ---- */
HS_INLINE void hs_triangles(hs_uint slot, hs_uint flip, HS_GLOBAL const hs_active* active,
                            HS_GLOBAL const hs_int* edge_vertex, HS_GLOBAL hs_uint* out_triangles,
                            HS_GLOBAL hs_int* out_triangle_tet) {
  HS_GLOBAL const hs_uint* rec = (HS_GLOBAL const hs_uint*)active + 4u * slot;
  const hs_uint tet = rec[0], word = HS_CASE_TRIANGLE_WORD[rec[1] & 15u], first = rec[2];
  const hs_uint row = 6u * slot, one = 1u + flip, two = 2u - flip;
  out_triangles[3u * first] = (hs_uint)edge_vertex[row + hs_word_edge(word, 0u)];
  out_triangles[3u * first + 1u] = (hs_uint)edge_vertex[row + hs_word_edge(word, one)];
  out_triangles[3u * first + 2u] = (hs_uint)edge_vertex[row + hs_word_edge(word, two)];
  out_triangle_tet[first] = (hs_int)tet;
  if ((word & 15u) == 2u) {
    out_triangles[3u * first + 3u] = (hs_uint)edge_vertex[row + hs_word_edge(word, 3u)];
    out_triangles[3u * first + 4u] = (hs_uint)edge_vertex[row + hs_word_edge(word, 3u + one)];
    out_triangles[3u * first + 5u] = (hs_uint)edge_vertex[row + hs_word_edge(word, 3u + two)];
    out_triangle_tet[first + 1u] = (hs_int)tet;
  }
}

#endif
