/* Cell-tuples and tnext (Laszlo 1990, Section 4, corrected: docs/DESIGN.md,
 * "Cell-tuples and tnext").
 *
 * A cell-tuple a = (t, p0, p1, p2, p3) names vertex p0, edge p0p1, facet p0p1p2 and
 * tetrahedron t. Here the labels are one permutation code (perm_code.h): p_k = image of k.
 *
 * tnext moves to the next tetrahedron around edge p0p1 across facet p0p1p2:
 *   u = adj[t][p3], s = pmt[t][p3], tnext(a) = (u, s[p0], s[p1], s[p3], s[p2]).
 * The paper's Figure 5 keeps (s[p2], s[p3]) in place, which makes the next call cross the same
 * facet back to t; swapping them makes the walk go round the edge and close after deg(e) steps.
 *
 * Two storage forms are supported, one routine each:
 *  - host form: adj (int32, 4 per tet, -1 on a boundary facet) and pmt (one byte per facet);
 *  - device form: one 32-bit gluing word per facet, (neighbour << 5) | permutation index,
 *    HS_GLUE_BOUNDARY on a boundary facet. Neighbour ids must be below 2^27.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_TNEXT_H
#define HS_KERNELS_COMMON_TNEXT_H

#include "common/perm_code.h"

typedef struct {
  hs_int tet;    /* tetrahedron id, -1 after stepping off a boundary facet */
  hs_uint perm;  /* labels p0..p3 packed as a permutation code */
} hs_cell_tuple;

#define HS_GLUE_BOUNDARY 0xFFFFFFFFu
#define HS_GLUE_MAX_TETS (1 << 27)

HS_INLINE hs_uint hs_glue_pack(hs_int neighbour, hs_uint perm_code) {
  return neighbour < 0 ? HS_GLUE_BOUNDARY
                       : (((hs_uint)neighbour) << 5) | hs_perm_index(perm_code);
}
HS_INLINE hs_int hs_glue_tet(hs_uint glue) {
  return glue == HS_GLUE_BOUNDARY ? -1 : (hs_int)(glue >> 5);
}
HS_INLINE hs_uint hs_glue_perm(hs_uint glue) { return HS_PERM_BY_INDEX[glue & 31u]; }

/* Bit k set when the permutation of dense index k is even (a gluing that reverses the
 * orientation chosen on its two sides: only non-orientable complexes have them). */
#define HS_PERM_EVEN_MASK 0x999999u
HS_INLINE hs_uint hs_glue_is_even(hs_uint glue) {
  return glue == HS_GLUE_BOUNDARY ? 0u : (HS_PERM_EVEN_MASK >> (glue & 31u)) & 1u;
}

/* Labels p0..p3 of the next tuple, given the gluing permutation s across facet p3. */
HS_INLINE hs_uint hs_tnext_labels(hs_uint labels, hs_uint s) {
  return hs_perm_make(hs_perm_image(s, hs_perm_image(labels, 0u)),
                      hs_perm_image(s, hs_perm_image(labels, 1u)),
                      hs_perm_image(s, hs_perm_image(labels, 3u)),
                      hs_perm_image(s, hs_perm_image(labels, 2u)));
}

/* tnext on the host form. Precondition: a.tet is a valid tetrahedron id. */
HS_INLINE hs_cell_tuple hs_tnext(hs_cell_tuple a, HS_GLOBAL const hs_int* adj,
                                 HS_GLOBAL const hs_uchar* pmt) {
  hs_uint p3 = hs_perm_image(a.perm, 3u);
  hs_uint facet = 4u * (hs_uint)a.tet + p3;
  hs_cell_tuple b;
  b.tet = adj[facet];
  b.perm = hs_tnext_labels(a.perm, pmt[facet]);
  return b;
}

/* tnext on the device form. Precondition: a.tet is a valid tetrahedron id. */
HS_INLINE hs_cell_tuple hs_tnext_glued(hs_cell_tuple a, HS_GLOBAL const hs_uint* glue) {
  hs_uint word = glue[4u * (hs_uint)a.tet + hs_perm_image(a.perm, 3u)];
  hs_cell_tuple b;
  b.tet = hs_glue_tet(word);
  b.perm = word == HS_GLUE_BOUNDARY ? a.perm : hs_tnext_labels(a.perm, hs_glue_perm(word));
  return b;
}

#endif
