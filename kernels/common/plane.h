/* The slicing hyperplane as the kernels see it, and the point where an edge crosses it
 * (docs/DESIGN.md, "Cross-sections").
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_PLANE_H
#define HS_KERNELS_COMMON_PLANE_H

#include "common/tables.h"
#include "common/vec4.h"

/* The slicing hyperplane: unit normal n, offset d, orthonormal basis e1, e2, e3 of n's
 * complement (the 3D coordinates of the output). flip is 1 when (e1, e2, e3, n) is
 * left-handed: the winding is then reversed, so that the surface of an oriented manifold
 * faces the same geometric way whatever the basis. Passed to kernels by value: 80 bytes on
 * both sides (host/engine/kernel_abi.h). */
typedef struct {
  HS_ALIGN16 hs_float4 n;
  HS_ALIGN16 hs_float4 e1;
  HS_ALIGN16 hs_float4 e2;
  HS_ALIGN16 hs_float4 e3;
  float d;
  hs_uint flip;
  hs_uint axes; /* 1 when e1, e2, e3 are the x, y and z axes (n = +-w, the paper's slices) */
} hs_plane;

/* A crossed edge: its vertices in global id order (a < b) and where H cuts it,
 * x = x_a + (x_b - x_a) t, t = s_a / (s_a - s_b). Every tetrahedron around the edge computes
 * the same bits. The edge point, the paper's interpolated angle and the exact shading normal
 * all use it. */
typedef struct {
  hs_int a, b;
  float t;
} hs_edge_cut;

/* The labels of local edge e in global vertex order: la | lb << 2. The order of two vertex
 * ids is a coin toss to a branch predictor, so the swap must not be a branch: Clang (the
 * kernels) makes the select a conditional move, GCC (the sequential path) made it a branch,
 * a mispredicted one per edge point in two (measured), so the host swaps by masks instead
 * (which Clang compiles slower than its select: measured too). Both give the same labels. */
HS_INLINE hs_uint hs_edge_labels(hs_int4 v, hs_uint e) {
  const hs_int ids[4] = {v.x, v.y, v.z, v.w};
  const hs_uint la = HS_EDGE_END[e][0], lb = HS_EDGE_END[e][1];
#ifdef __OPENCL_VERSION__
  return ids[lb] < ids[la] ? lb | (la << 2) : la | (lb << 2);
#else
  const hs_uint swap = 0u - (hs_uint)(ids[lb] < ids[la] ? 1u : 0u);
  const hs_uint x = (la ^ lb) & swap;
  return (la ^ x) | ((lb ^ x) << 2);
#endif
}

/* Local edge e of a tetrahedron with vertex ids v and side values sv by label (loaded once by
 * the caller). */
HS_INLINE hs_edge_cut hs_edge_cut_of(hs_int4 v, hs_uint e, const float* sv) {
  const hs_int ids[4] = {v.x, v.y, v.z, v.w};
  const hs_uint l = hs_edge_labels(v, e), la = l & 3u, lb = l >> 2;
  hs_edge_cut x;
  x.a = ids[la];
  x.b = ids[lb];
  x.t = sv[la] / (sv[la] - sv[lb]);
  return x;
}

/* The point where local edge e crosses H, in R^4, from the vertex positions x by label: the
 * interpolation runs in global vertex order, so every tetrahedron around the edge gets the
 * same bits. */
HS_INLINE hs_float4 hs_edge_point_of(hs_int4 v, hs_uint e, const hs_float4* x, const float* sv) {
  const hs_uint l = hs_edge_labels(v, e), la = l & 3u, lb = l >> 2;
  const float t = sv[la] / (sv[la] - sv[lb]);
  return x[la] + (x[lb] - x[la]) * t;
}

/* Its coordinates in H's basis (w = 0). Along the axes they are x, y, z themselves: the dot
 * products' values (but for the sign of a zero) without their twelve multiplications. */
HS_INLINE hs_float4 hs_in_plane(hs_float4 p, hs_plane H) {
  if (H.axes) return HS_F4(p.x, p.y, p.z, 0.0f);
  return HS_F4(hs_dot4(p, H.e1), hs_dot4(p, H.e2), hs_dot4(p, H.e3), 0.0f);
}

#endif
