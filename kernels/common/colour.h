/* The colour of the orientation angle (docs/DESIGN.md, "Colours"), shared by the kernels, the
 * sequential path, the colour bar of the pictures and the viewer's panel.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_COLOUR_H
#define HS_KERNELS_COMMON_COLOUR_H

#include "common/vec4.h"

/* The six sectors of the hue circle: each channel is base + slope f within a sector (f the
 * position in it), which gives exactly the values 0, 1, f and 1 - f of the usual HSV
 * if-chain; as tables, the colour is straight-line code that a compiler can vectorize. */
HS_CONSTANT float HS_HUE_RED[2][6] = {{1.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, -1.0f, 0.0f, 0.0f, 1.0f, 0.0f}};
HS_CONSTANT float HS_HUE_GREEN[2][6] = {{0.0f, 1.0f, 1.0f, 1.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f, -1.0f, 0.0f, 0.0f}};
HS_CONSTANT float HS_HUE_BLUE[2][6] = {{0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 1.0f, 0.0f, 0.0f, -1.0f}};

/* Colour of an orientation angle theta in [0, pi], packed 0xAABBGGRR: linear hue
 * 120 + 240 (pi - theta) / pi degrees (blue at pi/2, red towards 0, green towards pi), full
 * saturation and value. */
HS_INLINE hs_uint hs_angle_rgba(float theta) {
  float hue = 120.0f + 240.0f * (HS_PI - theta) / HS_PI;
  if (hue >= 360.0f) hue -= 360.0f;
  const float h = hue / 60.0f;
  const float sector = HS_FLOOR(h);
  const float f = h - sector;
  const int k = (int)sector;
  const hs_uint j = (k >= 0 && k < 5) ? (hs_uint)k : 5u;
  const float r = HS_HUE_RED[0][j] + HS_HUE_RED[1][j] * f;
  const float g = HS_HUE_GREEN[0][j] + HS_HUE_GREEN[1][j] * f;
  const float b = HS_HUE_BLUE[0][j] + HS_HUE_BLUE[1][j] * f;
  const hs_uint R = (hs_uint)(r * 255.0f + 0.5f), G = (hs_uint)(g * 255.0f + 0.5f), B = (hs_uint)(b * 255.0f + 0.5f);
  return R | (G << 8) | (B << 16) | (255u << 24);
}

#endif
