/* The colour of the orientation angle (docs/DESIGN.md, "Colours"), shared by the kernels, the
 * sequential path, the colour bar of the pictures and the viewer's panel.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_COLOUR_H
#define HS_KERNELS_COMMON_COLOUR_H

#include "common/vec4.h"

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

#endif
