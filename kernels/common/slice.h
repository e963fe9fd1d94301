/* One slice of a tet complex by the hyperplane n.x = d, step by step (DESIGN.md,
 * "Cross-sections"). Every step is a function over one virtual processor (a vertex, a
 * tetrahedron, an active tetrahedron or a block of tetrahedra); the OpenCL kernels and the
 * sequential path call the same functions, in the same order.
 *
 * Conventions:
 *  - s(v) = n.x(v) - d; a vertex is "above or on" (state 1) when s >= 0; the case index of a
 *    tetrahedron is sum(state_i << i) over its labels.
 *  - Local edge e joins labels HS_EDGE_END[e][0] < HS_EDGE_END[e][1]:
 *    0:01 1:02 2:03 3:12 4:13 5:23.
 *  - An edge point is x_a + (x_b - x_a) s_a / (s_a - s_b) with a, b ordered by global vertex
 *    id, so every tetrahedron around the edge computes the same bits.
 *  - Triangles follow the tetrahedron's orientation (HS_CASE_EDGES was generated on a positive
 *    tetrahedron with the normal pointing from the side above to the side below), so a
 *    consistently oriented complex gives a consistently oriented surface.
 *  - Each edge has one owner: the first (tetrahedron, local edge) of its ring in tetrahedron
 *    order (owner_mask bit e of tetrahedron t). The owner of a crossed edge walks the ring with
 *    tnext, gathers polygon normals and tetrahedron 4-normals, names the surface vertex and
 *    tells every tetrahedron of the ring its id.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_SLICE_H
#define HS_KERNELS_COMMON_SLICE_H

#include "cell_tuple.h"

/* Tetrahedra per block of the culling and of the enumeration scan: a compile-time power of two,
 * so that a work-item finds its block with a shift. */
#define HS_SCAN_BLOCK 256u
#define HS_MAX_RING 4096 /* a longer ring means a corrupt complex: the walk stops */
#define HS_PI 3.14159265358979323846f

HS_CONSTANT hs_uchar HS_EDGE_END[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
/* Cell-tuple labels (a, b, c, d) whose edge p0p1 is local edge e. */
HS_CONSTANT hs_uchar HS_EDGE_TUPLE[6] = {0xE4, 0x78, 0x9C, 0xC9, 0x2D, 0x4E};
/* Local edge of labels (a, b), a != b. */
HS_CONSTANT hs_uchar HS_EDGE_OF[4][4] = {{255, 0, 1, 2}, {0, 255, 3, 4}, {1, 3, 255, 5}, {2, 4, 5, 255}};
/* Per case: triangles, crossed-edge mask, and the triangles' local edges. */
HS_CONSTANT hs_uchar HS_CASE_TRIANGLES[16] = {0, 1, 1, 2, 1, 2, 2, 1, 1, 2, 2, 1, 2, 1, 1, 0};
HS_CONSTANT hs_uchar HS_CASE_CROSSED[16] = {0x00, 0x07, 0x19, 0x1E, 0x2A, 0x2D, 0x33, 0x34,
                                            0x34, 0x33, 0x2D, 0x2A, 0x1E, 0x19, 0x07, 0x00};
HS_CONSTANT hs_uchar HS_CASE_EDGES[16][6] = {
    {255, 255, 255, 255, 255, 255}, {2, 0, 1, 255, 255, 255}, {3, 0, 4, 255, 255, 255},
    {3, 1, 2, 3, 2, 4},             {5, 1, 3, 255, 255, 255}, {5, 2, 0, 5, 0, 3},
    {5, 1, 0, 5, 0, 4},             {5, 2, 4, 255, 255, 255}, {4, 2, 5, 255, 255, 255},
    {4, 0, 1, 4, 1, 5},             {3, 0, 2, 3, 2, 5},       {3, 1, 5, 255, 255, 255},
    {4, 2, 1, 4, 1, 3},             {4, 0, 3, 255, 255, 255}, {1, 0, 2, 255, 255, 255},
    {255, 255, 255, 255, 255, 255}};

/* Hue modes. */
#define HS_HUE_ROUTED 0u /* 4-normals of the ring's tetrahedra, gathered by the routed message */
#define HS_HUE_VERTEX 1u /* the paper's: vertex 4-normals, angle interpolated along the edge */

/* The slicing hyperplane: unit normal n, offset d, orthonormal basis e1, e2, e3 of n's
 * complement (the 3D coordinates of the output). flip is 1 when (e1, e2, e3, n) is
 * left-handed: the winding is then reversed, so that the surface of an oriented manifold
 * faces the same geometric way whatever the basis. */
typedef struct {
  hs_float4 n, e1, e2, e3;
  float d;
  hs_uint flip;
} hs_plane;

HS_INLINE float hs_dot4(hs_float4 a, hs_float4 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

HS_INLINE hs_float4 hs_cross3(hs_float4 a, hs_float4 b) {
  return HS_F4(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x, 0.0f);
}

HS_CONSTANT hs_uchar HS_POPCOUNT6[64] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4, 1, 2, 2, 3, 2, 3,
                                         3, 4, 2, 3, 3, 4, 3, 4, 4, 5, 1, 2, 2, 3, 2, 3, 3, 4, 2, 3, 3, 4,
                                         3, 4, 4, 5, 2, 3, 3, 4, 3, 4, 4, 5, 3, 4, 4, 5, 4, 5, 5, 6};
HS_INLINE hs_uint hs_popcount6(hs_uint m) { return HS_POPCOUNT6[m & 63u]; }

/* The 4-normal of a tetrahedron: generalized cross product of its edge vectors, with
 * det(e1, e2, e3, N) > 0 (mesh/complex.h, tet_normal4). */
HS_INLINE hs_float4 hs_tet_normal4(hs_float4 x0, hs_float4 x1, hs_float4 x2, hs_float4 x3) {
  const hs_float4 a = x1 - x0, b = x2 - x0, c = x3 - x0;
  const float m0 = a.y * (b.z * c.w - b.w * c.z) - a.z * (b.y * c.w - b.w * c.y) + a.w * (b.y * c.z - b.z * c.y);
  const float m1 = a.x * (b.z * c.w - b.w * c.z) - a.z * (b.x * c.w - b.w * c.x) + a.w * (b.x * c.z - b.z * c.x);
  const float m2 = a.x * (b.y * c.w - b.w * c.y) - a.y * (b.x * c.w - b.w * c.x) + a.w * (b.x * c.y - b.y * c.x);
  const float m3 = a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
  return HS_F4(-m0, m1, -m2, m3);
}

/* Colour of an orientation angle theta in [0, pi], packed 0xAABBGGRR: linear hue
 * 120 + 240 (pi - theta) / pi degrees (blue at pi/2, red towards 0, green towards pi), full
 * saturation and value. */
HS_INLINE hs_uint hs_angle_rgba(float theta) {
  float hue = 120.0f + 240.0f * (HS_PI - theta) / HS_PI;
  if (hue >= 360.0f) hue -= 360.0f;
  const float h = hue / 60.0f;
  const float sector = HS_FLOOR(h);
  const float f = h - sector;
  float r = 0.0f, g = 0.0f, b = 0.0f;
  const int k = (int)sector;
  if (k == 0) { r = 1.0f; g = f; }
  else if (k == 1) { r = 1.0f - f; g = 1.0f; }
  else if (k == 2) { g = 1.0f; b = f; }
  else if (k == 3) { g = 1.0f - f; b = 1.0f; }
  else if (k == 4) { r = f; b = 1.0f; }
  else { r = 1.0f; b = 1.0f - f; }
  const hs_uint R = (hs_uint)(r * 255.0f + 0.5f), G = (hs_uint)(g * 255.0f + 0.5f), B = (hs_uint)(b * 255.0f + 0.5f);
  return R | (G << 8) | (B << 16) | (255u << 24);
}

HS_INLINE float hs_clamp_unit(float x) { return HS_FMAX(-1.0f, HS_FMIN(1.0f, x)); }

/* ---- Step 1, one virtual processor per vertex: its signed value. Adding +0 turns a -0
 * into +0, so that the sign bit alone tells "above or on" (s >= 0) from "below". ---- */
HS_INLINE float hs_vertex_side(hs_float4 x, hs_float4 n, float d) { return (hs_dot4(n, x) - d) + 0.0f; }

/* The state bit of a signed value: 1 when s >= 0 (sign bit clear). Integer work rather than
 * a float compare and select, which PoCL's vectorizer turns into code four times slower. */
HS_INLINE hs_uint hs_state(HS_GLOBAL const float* s, hs_int v) {
  return (HS_AS_UINT(s[v]) >> 31) ^ 1u;
}

/* ---- Step 2, one per tetrahedron: the case index of vertices a, b, c, d (labels 0..3).
 * A macro, expanded in the kernel's body: measured on PoCL 3.1, a helper function doing the
 * four gathers runs 4x slower than the same gathers written in the kernel. ---- */
#define HS_CASE_INDEX(s, a, b, c, d) \
  (hs_state((s), (a)) | (hs_state((s), (b)) << 1) | (hs_state((s), (c)) << 2) | (hs_state((s), (d)) << 3))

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

/* The live blocks in order: list[0..count) and list[nblocks] = count. One processor. */
HS_INLINE void hs_list_live(hs_uint nblocks, HS_GLOBAL const hs_uchar* live, HS_GLOBAL hs_uint* list) {
  hs_uint n = 0u;
  for (hs_uint b = 0u; b < nblocks; ++b)
    if (live[b]) list[n++] = b;
  list[nblocks] = n;
}

/* ---- Step 3, enumeration by scan, one per block of tetrahedra [first, end). ---- */
/* Counts of the block: x triangles, y active tetrahedra, z surface vertices (owned crossed
 * edges). */
HS_INLINE hs_uint4 hs_block_count(hs_uint first, hs_uint end, HS_GLOBAL const hs_uchar* cases,
                                  HS_GLOBAL const hs_uchar* owner_mask) {
  hs_uint tri = 0u, act = 0u, vert = 0u;
  for (hs_uint t = first; t < end; ++t) {
    const hs_uint c = cases[t];
    tri += HS_CASE_TRIANGLES[c];
    act += HS_CASE_TRIANGLES[c] ? 1u : 0u;
    vert += hs_popcount6(HS_CASE_CROSSED[c] & owner_mask[t]);
  }
  hs_uint4 r;
  r.x = tri; r.y = act; r.z = vert; r.w = 0u;
  return r;
}

/* Exclusive scan of the block counts in place; the totals land in sums[nblocks]. */
HS_INLINE void hs_scan_blocks(hs_uint nblocks, HS_GLOBAL hs_uint4* sums) {
  hs_uint4 run;
  run.x = 0u; run.y = 0u; run.z = 0u; run.w = 0u;
  for (hs_uint b = 0u; b <= nblocks; ++b) {
    const hs_uint4 c = b < nblocks ? sums[b] : run;
    sums[b] = run;
    if (b < nblocks) { run.x += c.x; run.y += c.y; run.z += c.z; }
  }
}

/* Slots of the block's active tetrahedra, in tetrahedron order: active_tets[slot] = t,
 * slot_of[t] = slot, bases[slot] = (first triangle, first surface vertex). */
HS_INLINE void hs_compact_block(hs_uint first, hs_uint end, hs_uint4 base,
                                HS_GLOBAL const hs_uchar* cases, HS_GLOBAL const hs_uchar* owner_mask,
                                HS_GLOBAL hs_int* active_tets, HS_GLOBAL hs_int* slot_of,
                                HS_GLOBAL hs_uint* bases) {
  hs_uint tri = base.x, slot = base.y, vert = base.z;
  for (hs_uint t = first; t < end; ++t) {
    const hs_uint c = cases[t];
    if (!HS_CASE_TRIANGLES[c]) continue;
    active_tets[slot] = (hs_int)t;
    slot_of[t] = (hs_int)slot;
    bases[2u * slot] = tri;
    bases[2u * slot + 1u] = vert;
    tri += HS_CASE_TRIANGLES[c];
    vert += hs_popcount6(HS_CASE_CROSSED[c] & owner_mask[t]);
    ++slot;
  }
}

/* The point where local edge e of a tetrahedron crosses H, in R^4 (global vertex order). */
HS_INLINE hs_float4 hs_edge_point(hs_int4 v, hs_uint e, HS_GLOBAL const hs_float4* pos,
                                  HS_GLOBAL const float* s) {
  const hs_int ids[4] = {v.x, v.y, v.z, v.w};
  hs_int a = ids[HS_EDGE_END[e][0]], b = ids[HS_EDGE_END[e][1]];
  if (b < a) { const hs_int t = a; a = b; b = t; }
  const float sa = s[a], sb = s[b];
  const hs_float4 xa = pos[a], xb = pos[b];
  return xa + (xb - xa) * (sa / (sa - sb));
}

/* Its coordinates in H's basis (w = 0). */
HS_INLINE hs_float4 hs_in_plane(hs_float4 p, hs_plane H) {
  return HS_F4(hs_dot4(p, H.e1), hs_dot4(p, H.e2), hs_dot4(p, H.e3), 0.0f);
}

/* ---- Step 4, one per active tetrahedron: the polygon's normal (area-weighted, in H's
 * coordinates) and the tetrahedron's 4-normal, side by side in normals[2 slot], [2 slot + 1]
 * so that the router reads one cache line per step. ---- */
HS_INLINE void hs_polygon(hs_uint slot, hs_int t, HS_GLOBAL const hs_int4* tets, HS_GLOBAL const hs_float4* pos,
                          HS_GLOBAL const float* s, hs_uint c, hs_plane H, HS_GLOBAL hs_float4* normals) {
  const hs_int4 v = tets[t];
  hs_float4 q[6];
  const hs_uint crossed = HS_CASE_CROSSED[c];
  for (hs_uint e = 0u; e < 6u; ++e)
    q[e] = ((crossed >> e) & 1u) ? hs_in_plane(hs_edge_point(v, e, pos, s), H) : HS_F4(0.0f, 0.0f, 0.0f, 0.0f);
  hs_float4 sum = HS_F4(0.0f, 0.0f, 0.0f, 0.0f);
  for (hs_uint k = 0u; k < HS_CASE_TRIANGLES[c]; ++k) {
    const hs_float4 q0 = q[HS_CASE_EDGES[c][3u * k]];
    const hs_float4 q1 = q[HS_CASE_EDGES[c][3u * k + 1u + H.flip]];
    const hs_float4 q2 = q[HS_CASE_EDGES[c][3u * k + 2u - H.flip]];
    sum = sum + hs_cross3(q1 - q0, q2 - q0);
  }
  normals[2u * slot] = sum;
  normals[2u * slot + 1u] = hs_tet_normal4(pos[v.x], pos[v.y], pos[v.z], pos[v.w]);
}

/* ---- Step 5, one per active tetrahedron: the router. For each crossed edge it owns, the
 * message walks the ring with tnext, summing the polygon normals and 4-normals of the
 * tetrahedra it passes and leaving the surface vertex id with each of them
 * (edge_vertex[6 slot + local edge]); back home it writes the surface vertex: position in
 * H's coordinates, unit normal with the orientation angle in w, colour. ---- */
HS_INLINE void hs_route(hs_uint slot, HS_GLOBAL const hs_int* active_tets, HS_GLOBAL const hs_int* slot_of,
                        HS_GLOBAL const hs_int4* tets, HS_GLOBAL const hs_uint* glue,
                        HS_GLOBAL const hs_uchar* owner_mask, HS_GLOBAL const hs_uchar* cases,
                        HS_GLOBAL const hs_float4* pos, HS_GLOBAL const float* s,
                        HS_GLOBAL const hs_float4* vertex_normal4, hs_plane H, hs_uint hue_mode,
                        HS_GLOBAL const hs_uint* bases, HS_GLOBAL const hs_float4* normals,
                        HS_GLOBAL hs_int* edge_vertex,
                        HS_GLOBAL hs_float4* out_pos, HS_GLOBAL hs_float4* out_normal,
                        HS_GLOBAL hs_uint* out_rgba) {
  const hs_int t = active_tets[slot];
  const hs_uint c = cases[t];
  const hs_uint owned = HS_CASE_CROSSED[c] & owner_mask[t];
  hs_uint vid = bases[2u * slot + 1u];
  for (hs_uint e = 0u; e < 6u; ++e) {
    if (!((owned >> e) & 1u)) continue;
    hs_float4 sum_n = HS_F4(0.0f, 0.0f, 0.0f, 0.0f), sum_n4 = HS_F4(0.0f, 0.0f, 0.0f, 0.0f);
    hs_cell_tuple a;
    a.tet = t;
    a.perm = HS_EDGE_TUPLE[e];
    for (int step = 0; step < HS_MAX_RING; ++step) {
      const hs_int u = slot_of[a.tet];
      sum_n = sum_n + normals[2 * u];
      sum_n4 = sum_n4 + normals[2 * u + 1];
      edge_vertex[6 * u + HS_EDGE_OF[hs_perm_image(a.perm, 0u)][hs_perm_image(a.perm, 1u)]] = (hs_int)vid;
      a = hs_tnext_glued(a, glue);
      if (a.tet < 0 || (a.tet == t && a.perm == HS_EDGE_TUPLE[e])) break;
    }
    const hs_int4 v = tets[t];
    const hs_float4 p = hs_edge_point(v, e, pos, s);
    float theta;
    if (hue_mode == HS_HUE_VERTEX) {
      const hs_int ids[4] = {v.x, v.y, v.z, v.w};
      hs_int ia = ids[HS_EDGE_END[e][0]], ib = ids[HS_EDGE_END[e][1]];
      if (ib < ia) { const hs_int tmp = ia; ia = ib; ib = tmp; }
      const float ta = HS_ACOS(hs_clamp_unit(hs_dot4(vertex_normal4[ia], H.n)));
      const float tb = HS_ACOS(hs_clamp_unit(hs_dot4(vertex_normal4[ib], H.n)));
      theta = ta + (tb - ta) * (s[ia] / (s[ia] - s[ib]));
    } else {
      const float len2 = hs_dot4(sum_n4, sum_n4);
      theta = len2 > 0.0f ? HS_ACOS(hs_clamp_unit(hs_dot4(sum_n4, H.n) * HS_RSQRT(len2))) : 0.5f * HS_PI;
    }
    const float n2 = hs_dot4(sum_n, sum_n);
    const hs_float4 nrm = n2 > 0.0f ? sum_n * HS_RSQRT(n2) : HS_F4(0.0f, 0.0f, 1.0f, 0.0f);
    out_pos[vid] = hs_in_plane(p, H);
    out_normal[vid] = HS_F4(nrm.x, nrm.y, nrm.z, theta);
    out_rgba[vid] = hs_angle_rgba(theta);
    ++vid;
  }
}

/* ---- Step 6, one per active tetrahedron: its triangles as surface vertex ids. ---- */
HS_INLINE void hs_triangles(hs_uint slot, hs_uint flip, HS_GLOBAL const hs_int* active_tets, HS_GLOBAL const hs_uchar* cases,
                            HS_GLOBAL const hs_uint* bases, HS_GLOBAL const hs_int* edge_vertex,
                            HS_GLOBAL hs_uint* out_triangles, HS_GLOBAL hs_int* out_triangle_tet) {
  const hs_int t = active_tets[slot];
  const hs_uint c = cases[t];
  const hs_uint first = bases[2u * slot];
  for (hs_uint k = 0u; k < HS_CASE_TRIANGLES[c]; ++k) {
    for (hs_uint j = 0u; j < 3u; ++j) {
      const hs_uint corner = (flip && j > 0u) ? 3u - j : j;
      out_triangles[3u * (first + k) + j] = (hs_uint)edge_vertex[6u * slot + HS_CASE_EDGES[c][3u * k + corner]];
    }
    out_triangle_tet[first + k] = t;
  }
}

#endif
