/* Vector arithmetic spelled out operation by operation, so that both paths round alike
 * (common/portable.h): dot products, the 3D cross product, the 4-normal of a tetrahedron.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_VEC4_H
#define HS_KERNELS_COMMON_VEC4_H

#include "common/portable.h"

#define HS_PI 3.14159265358979323846f

HS_INLINE float hs_dot4(hs_float4 a, hs_float4 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

HS_INLINE hs_float4 hs_cross3(hs_float4 a, hs_float4 b) {
  return HS_F4(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x, 0.0f);
}

HS_INLINE float hs_clamp_unit(float x) { return HS_FMAX(-1.0f, HS_FMIN(1.0f, x)); }

/* The 4-normal of a tetrahedron: generalized cross product of its edge vectors, with
 * det(e1, e2, e3, N) > 0 (the host's double version is complex/normals.h, tet_normal4). */
HS_INLINE hs_float4 hs_tet_normal4(hs_float4 x0, hs_float4 x1, hs_float4 x2, hs_float4 x3) {
  const hs_float4 a = x1 - x0, b = x2 - x0, c = x3 - x0;
  const float m0 = a.y * (b.z * c.w - b.w * c.z) - a.z * (b.y * c.w - b.w * c.y) + a.w * (b.y * c.z - b.z * c.y);
  const float m1 = a.x * (b.z * c.w - b.w * c.z) - a.z * (b.x * c.w - b.w * c.x) + a.w * (b.x * c.z - b.z * c.x);
  const float m2 = a.x * (b.y * c.w - b.w * c.y) - a.y * (b.x * c.w - b.w * c.x) + a.w * (b.x * c.y - b.y * c.x);
  const float m3 = a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x);
  return HS_F4(-m0, m1, -m2, m3);
}

#endif
