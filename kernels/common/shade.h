/* The shading arithmetic of a surface vertex, once the router has gathered the sums around
 * its edge (docs/DESIGN.md, "Colours"): the orientation angle in either hue mode and the
 * unit shading normal.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_SHADE_H
#define HS_KERNELS_COMMON_SHADE_H

#include "common/plane.h"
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
/* A flag: the vertex 4-normals are the immersion's exact normals, so the shading normal uses
 * them (hs_exact_direction, hs_exact_blend). */
#define HS_SHADE_EXACT 4u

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
HS_INLINE float hs_vertex_angle(hs_edge_cut x, HS_GLOBAL const hs_float4* vertex_normal4, hs_float4 n) {
  const float ta = HS_ACOS(hs_clamp_unit(hs_dot4(vertex_normal4[x.a], n)));
  const float tb = HS_ACOS(hs_clamp_unit(hs_dot4(vertex_normal4[x.b], n)));
  return ta + (tb - ta) * x.t;
}

/* With exact vertex 4-normals: the 4-normal interpolated to the edge point and projected into
 * H is the section's normal there (the section's tangent space is the manifold's within H).
 * Its length is sin(theta): where the manifold is nearly tangent to H (theta near 0 or pi)
 * the projection says little, so it is blended with the ring's polygon normal, fully trusted
 * from sin(theta) = 0.5, and turned to the polygon normal's side (which carries the winding).
 * In two halves, so that the part that reads the vertex 4-normals runs where the edge's
 * vertices are loaded anyway (the polygon step) and the router only blends:
 * hs_exact_direction gives (unit projection, weight), weight -1 where there is no projection;
 * hs_exact_blend mixes it with the polygon normal. */
HS_INLINE hs_float4 hs_exact_direction(hs_edge_cut x, HS_GLOBAL const hs_float4* vertex_normal4, hs_plane H) {
  const hs_float4 n4 = vertex_normal4[x.a] + (vertex_normal4[x.b] - vertex_normal4[x.a]) * x.t;
  const hs_float4 proj = hs_in_plane(n4, H);
  const float len2 = hs_dot4(proj, proj), n42 = hs_dot4(n4, n4);
  if (!(len2 > 0.0f) || !(n42 > 0.0f)) return HS_F4(0.0f, 0.0f, 0.0f, -1.0f);
  const float sin_theta = HS_SQRT(len2 / n42);
  const hs_float4 exact = proj * HS_RSQRT(len2);
  return HS_F4(exact.x, exact.y, exact.z, HS_FMIN(1.0f, HS_FMAX(0.0f, (sin_theta - 0.15f) / 0.35f)));
}

HS_INLINE hs_float4 hs_exact_blend(hs_float4 polygon_normal, hs_float4 direction) {
  const float w = direction.w;
  if (w < 0.0f) return polygon_normal;
  hs_float4 exact = HS_F4(direction.x, direction.y, direction.z, 0.0f);
  if (hs_dot4(exact, polygon_normal) < 0.0f) exact = exact * -1.0f;
  const hs_float4 blend = exact * w + polygon_normal * (1.0f - w);
  const float b2 = hs_dot4(blend, blend);
  return b2 > 0.0f ? blend * HS_RSQRT(b2) : polygon_normal;
}

/* The unit shading normal from the summed polygon normals ((0, 0, 1) when they cancel). */
HS_INLINE hs_float4 hs_shading_normal(hs_float4 sum_n) {
  const float n2 = hs_dot4(sum_n, sum_n);
  return n2 > 0.0f ? sum_n * HS_RSQRT(n2) : HS_F4(0.0f, 0.0f, 1.0f, 0.0f);
}

#endif
