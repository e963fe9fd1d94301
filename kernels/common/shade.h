/* The shading arithmetic of a surface vertex, once the router has gathered the sums around
 * its edge (docs/DESIGN.md, "Colours"): the orientation angle in either hue mode and the
 * unit shading normal.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_SHADE_H
#define HS_KERNELS_COMMON_SHADE_H

#include "common/tables.h"
#include "common/vec4.h"

/* Hue modes. */
#define HS_HUE_ROUTED 0u /* 4-normals of the ring's tetrahedra, gathered by the routed message */
#define HS_HUE_VERTEX 1u /* the paper's: vertex 4-normals, angle interpolated along the edge */
/* A flag with either mode: show the folded angle min(theta, pi - theta). On a non-orientable
 * manifold the 4-normal, so theta, is defined only up to theta <-> pi - theta; the folded
 * angle is what is well defined (docs/DESIGN.md, "Colours"). */
#define HS_HUE_FOLD 2u
#define HS_HUE_MODE_MASK 1u

/* The angle as shown: theta, or folded into [0, pi/2]. */
HS_INLINE float hs_shown_angle(float theta, hs_uint hue_mode) {
  return (hue_mode & HS_HUE_FOLD) ? HS_FMIN(theta, HS_PI - theta) : theta;
}

/* Routed mode: the angle between the summed 4-normals of the ring and n (pi/2 when the sum
 * vanishes). */
HS_INLINE float hs_routed_angle(hs_float4 sum_n4, hs_float4 n) {
  const float len2 = hs_dot4(sum_n4, sum_n4);
  return len2 > 0.0f ? HS_ACOS(hs_clamp_unit(hs_dot4(sum_n4, n) * HS_RSQRT(len2))) : 0.5f * HS_PI;
}

/* The paper's mode: the angles of the edge's two vertex 4-normals with n, interpolated to the
 * edge point (global vertex order, as the edge point itself). */
HS_INLINE float hs_vertex_angle(hs_int4 v, hs_uint e, HS_GLOBAL const hs_float4* vertex_normal4,
                                HS_GLOBAL const float* s, hs_float4 n) {
  const hs_int ids[4] = {v.x, v.y, v.z, v.w};
  hs_int ia = ids[HS_EDGE_END[e][0]], ib = ids[HS_EDGE_END[e][1]];
  if (ib < ia) { const hs_int tmp = ia; ia = ib; ib = tmp; }
  const float ta = HS_ACOS(hs_clamp_unit(hs_dot4(vertex_normal4[ia], n)));
  const float tb = HS_ACOS(hs_clamp_unit(hs_dot4(vertex_normal4[ib], n)));
  return ta + (tb - ta) * (s[ia] / (s[ia] - s[ib]));
}

/* The unit shading normal from the summed polygon normals ((0, 0, 1) when they cancel). */
HS_INLINE hs_float4 hs_shading_normal(hs_float4 sum_n) {
  const float n2 = hs_dot4(sum_n, sum_n);
  return n2 > 0.0f ? sum_n * HS_RSQRT(n2) : HS_F4(0.0f, 0.0f, 1.0f, 0.0f);
}

#endif
