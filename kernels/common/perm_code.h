/* Permutations of the four local labels {0,1,2,3} of a tetrahedron, one byte each.
 *
 * Code layout (docs/DESIGN.md, "Permutations"): the image of label i sits in bits 2i..2i+1, so
 *   code = s(0) | s(1) << 2 | s(2) << 4 | s(3) << 6.
 * Not every byte is a permutation; hs_perm_is_valid() tells. The 24 permutations also have a
 * dense index 0..23 (lexicographic order of the image sequence) used where 5 bits must do: the
 * device-resident gluing word packs a neighbour id and a permutation index into 32 bits.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_PERM_CODE_H
#define HS_KERNELS_COMMON_PERM_CODE_H

#include "common/portable.h"

/* Image of label i under the permutation with code p. */
HS_INLINE hs_uint hs_perm_image(hs_uint p, hs_uint i) { return (p >> (2u * i)) & 3u; }

/* Code of the permutation with images (a, b, c, d). */
HS_INLINE hs_uint hs_perm_make(hs_uint a, hs_uint b, hs_uint c, hs_uint d) {
  return a | (b << 2) | (c << 4) | (d << 6);
}

/* The identity permutation, 0 1 2 3. */
#define HS_PERM_IDENTITY 0xE4u

/* 1 when the byte is a permutation (its four images are distinct), else 0. */
HS_INLINE hs_uint hs_perm_is_valid(hs_uint p) {
  hs_uint seen = 0u;
  for (hs_uint i = 0u; i < 4u; ++i) seen |= 1u << hs_perm_image(p, i);
  return (p <= 255u && seen == 15u) ? 1u : 0u;
}

/* Composition: (p o q)(i) = p(q(i)). */
HS_INLINE hs_uint hs_perm_compose(hs_uint p, hs_uint q) {
  hs_uint r = 0u;
  for (hs_uint i = 0u; i < 4u; ++i) r |= hs_perm_image(p, hs_perm_image(q, i)) << (2u * i);
  return r;
}

/* Inverse: inv(p)(p(i)) = i. */
HS_INLINE hs_uint hs_perm_inverse(hs_uint p) {
  hs_uint r = 0u;
  for (hs_uint i = 0u; i < 4u; ++i) r |= i << (2u * hs_perm_image(p, i));
  return r;
}

/* Sign: +1 for an even permutation, -1 for an odd one (by counting inversions). */
HS_INLINE int hs_perm_sign(hs_uint p) {
  int inversions = 0;
  for (hs_uint i = 0u; i < 4u; ++i)
    for (hs_uint j = i + 1u; j < 4u; ++j)
      if (hs_perm_image(p, i) > hs_perm_image(p, j)) ++inversions;
  return (inversions & 1) ? -1 : 1;
}

/* Dense index 0..23 of a permutation: the rank of its image sequence in lexicographic order. */
HS_INLINE hs_uint hs_perm_index(hs_uint p) {
  /* Lehmer code: digit i counts the later images smaller than image i. */
  hs_uint index = 0u;
  hs_uint radix[3] = {6u, 2u, 1u};
  for (hs_uint i = 0u; i < 3u; ++i) {
    hs_uint smaller = 0u;
    for (hs_uint j = i + 1u; j < 4u; ++j)
      if (hs_perm_image(p, j) < hs_perm_image(p, i)) ++smaller;
    index += smaller * radix[i];
  }
  return index;
}

/* Permutation codes in index order: hs_perm_index(HS_PERM_BY_INDEX[k]) == k. */
HS_CONSTANT hs_uchar HS_PERM_BY_INDEX[24] = {
    0xE4, 0xB4, 0xD8, 0x78, 0x9C, 0x6C, 0xE1, 0xB1, 0xC9, 0x39, 0x8D, 0x2D,
    0xD2, 0x72, 0xC6, 0x36, 0x4E, 0x1E, 0x93, 0x63, 0x87, 0x27, 0x4B, 0x1B};

#endif
