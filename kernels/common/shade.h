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

/* arccos of x in [-1, 1], within 1e-6 rad (the test Shade.ArcCosineWithinItsBound measures
 * it): Abramowitz and Stegun 4.4.46, acos(a) = sqrt(1 - a) p(a) on [0, 1] with p of degree 7
 * (error 2e-8 before float rounding), and acos(x) = pi - acos(-x) below 0. Straight-line
 * arithmetic in place of the library's acos, which is a call on both paths (glibc's, and
 * Sleef's on PoCL) that neither compiler inlines: it was a tenth of the router. */
HS_INLINE float hs_acos(float x) {
  const float a = HS_FABS(x);
  float p = -0.0012624911f;
  p = p * a + 0.0066700901f;
  p = p * a - 0.0170881256f;
  p = p * a + 0.0308918810f;
  p = p * a - 0.0501743046f;
  p = p * a + 0.0889789874f;
  p = p * a - 0.2145988016f;
  p = p * a + 1.5707963050f;
  const float r = HS_SQRT(1.0f - a) * p;
  return x < 0.0f ? HS_PI - r : r;
}

/* Routed mode, in two halves (the router's walk sums, its finishing takes the arc cosine):
 * the cosine of the angle between the summed 4-normals of the ring and n, clamped to [-1, 1],
 * or 2 when the sum vanishes; and the angle of such a cosine (pi/2 for 2). */
HS_INLINE float hs_routed_cosine(hs_float4 sum_n4, hs_float4 n) {
  const float len2 = hs_dot4(sum_n4, sum_n4);
  return len2 > 0.0f ? hs_clamp_unit(hs_dot4(sum_n4, n) * HS_RSQRT(len2)) : 2.0f;
}

HS_INLINE float hs_routed_angle(float cosine) { return cosine > 1.0f ? 0.5f * HS_PI : hs_acos(cosine); }

/* The sign of the edge's second vertex 4-normal that agrees with its first: 1, or -1 where
 * `align` is set (HS_HUE_FOLD: a non-orientable manifold's exact normals are normal lines, each
 * vertex's with either sign) and the two point apart. Along one edge of a mesh that resolves
 * the manifold the normal turns by much less than a right angle, so the dot product tells. */
HS_INLINE float hs_aligned_sign(hs_edge_cut x, HS_GLOBAL const hs_float4* vertex_normal4, hs_uint align) {
  return align && hs_dot4(vertex_normal4[x.a], vertex_normal4[x.b]) < 0.0f ? -1.0f : 1.0f;
}

/* The paper's mode: the angles of the edge's two vertex 4-normals with n, interpolated to the
 * edge point (global vertex order, as the edge point itself), the second normal's sign aligned
 * with the first's where `align` is set (hs_aligned_sign). */
HS_INLINE float hs_vertex_angle(hs_edge_cut x, HS_GLOBAL const hs_float4* vertex_normal4, hs_float4 n, hs_uint align) {
  const float ta = hs_acos(hs_clamp_unit(hs_dot4(vertex_normal4[x.a], n)));
  const float tb =
      hs_acos(hs_clamp_unit(hs_aligned_sign(x, vertex_normal4, align) * hs_dot4(vertex_normal4[x.b], n)));
  return ta + (tb - ta) * x.t;
}

/* With exact vertex 4-normals: the 4-normal interpolated to the edge point and projected into
 * H is the section's normal there (the section's tangent space is the manifold's within H).
 * Its length is sin(theta): where the manifold is nearly tangent to H (theta near 0 or pi)
 * the projection says little, so it is blended with the ring's polygon normal, fully trusted
 * from sin(theta) = 0.5, and turned to the polygon normal's side (which carries the winding).
 * In two halves, so that the part that reads the vertex 4-normals runs where the edge's
 * vertices are loaded anyway (the polygon step) and the router only blends:
 * hs_exact_direction gives (unit projection, weight), weight -1 where there is no projection
 * (the second normal's sign aligned where `align` is set, as for the hue);
 * hs_exact_blend mixes it with the polygon normal. */
HS_INLINE hs_float4 hs_exact_direction(hs_edge_cut x, HS_GLOBAL const hs_float4* vertex_normal4, hs_plane H,
                                       hs_uint align) {
  const hs_float4 nb = vertex_normal4[x.b] * hs_aligned_sign(x, vertex_normal4, align);
  const hs_float4 n4 = vertex_normal4[x.a] + (nb - vertex_normal4[x.a]) * x.t;
  const hs_float4 proj = hs_in_plane(n4, H);
  const float len2 = hs_dot4(proj, proj), n42 = hs_dot4(n4, n4);
  if (!(len2 > 0.0f) || !(n42 > 0.0f)) return HS_F4(0.0f, 0.0f, 0.0f, -1.0f);
  const float sin_theta = HS_SQRT(len2 / n42);
  const hs_float4 exact = proj * HS_RSQRT(len2);
  return HS_F4(exact.x, exact.y, exact.z, HS_FMIN(1.0f, HS_FMAX(0.0f, (sin_theta - 0.15f) / 0.35f)));
}

/* The blend of the unit polygon normal (x, y, z), in place, with the direction (dx, dy, dz,
 * weight w) of hs_exact_direction: unchanged where w < 0 (no projection) or the blend
 * vanishes. In scalars, for the vector code of hs_finish_vertex. */
HS_INLINE void hs_exact_blend(float* x, float* y, float* z, float dx, float dy, float dz, float w) {
  const float side = dx * *x + dy * *y + dz * *z < 0.0f ? -1.0f : 1.0f;
  const float bx = dx * side * w + *x * (1.0f - w), by = dy * side * w + *y * (1.0f - w);
  const float bz = dz * side * w + *z * (1.0f - w);
  const float b2 = bx * bx + by * by + bz * bz;
  const float r = HS_RSQRT(b2);
  const int keep = w < 0.0f || !(b2 > 0.0f);
  *x = keep ? *x : bx * r;
  *y = keep ? *y : by * r;
  *z = keep ? *z : bz * r;
}

/* The unit shading normal from the summed polygon normals (x, y, z), in place ((0, 0, 1) when
 * they cancel). In scalars, for the vector code of hs_finish_vertex. */
HS_INLINE void hs_shading_normal(float* x, float* y, float* z) {
  const float n2 = *x * *x + *y * *y + *z * *z;
  const float r = HS_RSQRT(n2);
  const int some = n2 > 0.0f;
  *x = some ? *x * r : 0.0f;
  *y = some ? *y * r : 0.0f;
  *z = some ? *z * r : 1.0f;
}

#endif
