/* The walk around an edge: from a cell-tuple whose edge p0p1 is the edge, tnext until the walk
 * is back at its start (a closed ring). On a boundary edge the ring is a path: when the walk
 * steps off a boundary facet it goes back to its start and walks the other way (labels p2
 * and p3 of the start swapped, so tnext crosses the start's other facet on the edge) to the
 * path's other end; every tetrahedron of the path is visited once (docs/DESIGN.md,
 * "Cell-tuples and tnext"). One helper for every walker: the host's search for edge owners
 * and the router's messages over a slice's ring records (docs/DESIGN.md, "Message routing").
 *
 *   hs_ring_walk w = hs_ring_begin(t, e);   // local edge e of tetrahedron t
 *   do { visit(w.tet, hs_ring_edge(&w)); } while (hs_ring_step(&w, glue));
 *
 * The walk is tnext's orbit on the flags of the edge; on a complex that passed the engine's
 * structural check (every gluing reciprocal and consistent) it is a cycle whose length is the
 * edge's degree, which the engine measures at upload to bound every walk.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_RING_H
#define HS_KERNELS_COMMON_RING_H

#include "common/tnext.h"
#include "common/tables.h"

/* tnext on labels named by their permutation index (HS_PERM_BY_INDEX): HS_TNEXT_BY_INDEX[l][g]
 * is the index of hs_tnext_labels(HS_PERM_BY_INDEX[l], HS_PERM_BY_INDEX[g]), g being the
 * gluing word's permutation index. A walk step is then one table read instead of eight
 * two-bit extractions and a repack (measured with the router's stream prefetch in place: route
 * 3.9 -> 3.5 ms OpenCL, 7.8 -> 6.8 sequential at 800k, w = 2.9; without the prefetch the walks
 * waited on memory and the table made no difference). A tabulation of cell_tuple.h's tnext,
 * not a second definition: a test (Ring.TablesTabulateTnext) checks every entry against
 * hs_tnext_labels. */
HS_CONSTANT hs_uchar HS_TNEXT_BY_INDEX[24][24] = {
    {1, 0, 3, 2, 5, 4, 7, 6, 9, 8, 11, 10, 13, 12, 15, 14, 17, 16, 19, 18, 21, 20, 23, 22},
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23},
    {3, 5, 1, 4, 0, 2, 9, 11, 7, 10, 6, 8, 15, 17, 13, 16, 12, 14, 21, 23, 19, 22, 18, 20},
    {2, 4, 0, 5, 1, 3, 8, 10, 6, 11, 7, 9, 14, 16, 12, 17, 13, 15, 20, 22, 18, 23, 19, 21},
    {5, 3, 4, 1, 2, 0, 11, 9, 10, 7, 8, 6, 17, 15, 16, 13, 14, 12, 23, 21, 22, 19, 20, 18},
    {4, 2, 5, 0, 3, 1, 10, 8, 11, 6, 9, 7, 16, 14, 17, 12, 15, 13, 22, 20, 23, 18, 21, 19},
    {7, 6, 13, 12, 19, 18, 1, 0, 15, 14, 21, 20, 3, 2, 9, 8, 23, 22, 5, 4, 11, 10, 17, 16},
    {6, 7, 12, 13, 18, 19, 0, 1, 14, 15, 20, 21, 2, 3, 8, 9, 22, 23, 4, 5, 10, 11, 16, 17},
    {9, 11, 15, 17, 21, 23, 3, 5, 13, 16, 19, 22, 1, 4, 7, 10, 18, 20, 0, 2, 6, 8, 12, 14},
    {8, 10, 14, 16, 20, 22, 2, 4, 12, 17, 18, 23, 0, 5, 6, 11, 19, 21, 1, 3, 7, 9, 13, 15},
    {11, 9, 17, 15, 23, 21, 5, 3, 16, 13, 22, 19, 4, 1, 10, 7, 20, 18, 2, 0, 8, 6, 14, 12},
    {10, 8, 16, 14, 22, 20, 4, 2, 17, 12, 23, 18, 5, 0, 11, 6, 21, 19, 3, 1, 9, 7, 15, 13},
    {13, 19, 7, 18, 6, 12, 15, 21, 1, 20, 0, 14, 9, 23, 3, 22, 2, 8, 11, 17, 5, 16, 4, 10},
    {12, 18, 6, 19, 7, 13, 14, 20, 0, 21, 1, 15, 8, 22, 2, 23, 3, 9, 10, 16, 4, 17, 5, 11},
    {15, 21, 9, 23, 11, 17, 13, 19, 3, 22, 5, 16, 7, 18, 1, 20, 4, 10, 6, 12, 0, 14, 2, 8},
    {14, 20, 8, 22, 10, 16, 12, 18, 2, 23, 4, 17, 6, 19, 0, 21, 5, 11, 7, 13, 1, 15, 3, 9},
    {17, 23, 11, 21, 9, 15, 16, 22, 5, 19, 3, 13, 10, 20, 4, 18, 1, 7, 8, 14, 2, 12, 0, 6},
    {16, 22, 10, 20, 8, 14, 17, 23, 4, 18, 2, 12, 11, 21, 5, 19, 0, 6, 9, 15, 3, 13, 1, 7},
    {19, 13, 18, 7, 12, 6, 21, 15, 20, 1, 14, 0, 23, 9, 22, 3, 8, 2, 17, 11, 16, 5, 10, 4},
    {18, 12, 19, 6, 13, 7, 20, 14, 21, 0, 15, 1, 22, 8, 23, 2, 9, 3, 16, 10, 17, 4, 11, 5},
    {21, 15, 23, 9, 17, 11, 19, 13, 22, 3, 16, 5, 18, 7, 20, 1, 10, 4, 12, 6, 14, 0, 8, 2},
    {20, 14, 22, 8, 16, 10, 18, 12, 23, 2, 17, 4, 19, 6, 21, 0, 11, 5, 13, 7, 15, 1, 9, 3},
    {23, 17, 21, 11, 15, 9, 22, 16, 19, 5, 13, 3, 20, 10, 18, 4, 7, 1, 14, 8, 12, 2, 6, 0},
    {22, 16, 20, 10, 14, 8, 23, 17, 18, 4, 12, 2, 21, 11, 19, 5, 6, 0, 15, 9, 13, 3, 7, 1}};
/* Per label index l: the facet p3 that tnext crosses, and the local edge p0p1 walked round.
 * Swapping p2 and p3 flips the index's lowest bit (index ^ 1). */
HS_CONSTANT hs_uchar HS_LABELS_FACET[24] = {3, 2, 3, 1, 2, 1, 3, 2, 3, 0, 2, 0, 3, 1, 3, 0, 1, 0, 2, 1, 2, 0, 1, 0};
HS_CONSTANT hs_uchar HS_LABELS_EDGE[24] = {0, 0, 1, 1, 2, 2, 0, 0, 3, 3, 4, 4, 1, 1, 3, 3, 5, 5, 2, 2, 4, 4, 5, 5};
/* The index of HS_EDGE_TUPLE[e]: labels whose edge p0p1 is local edge e. */
HS_CONSTANT hs_uchar HS_EDGE_TUPLE_INDEX[6] = {0, 3, 4, 8, 11, 16};

typedef struct {
  hs_int tet;          /* the tetrahedron the walk is at */
  hs_uint labels;      /* its labels, as a permutation index */
  hs_int from_tet;     /* where it started */
  hs_uint from_labels;
  hs_uint backward;    /* 1 once an open ring's walk has turned back at a boundary facet */
  float sign;          /* +1 where `tet` is oriented like the start, -1 across an odd number of
                          even gluings (non-orientable complexes only) */
} hs_ring_walk;

/* A walk round local edge e of tetrahedron tet. */
HS_INLINE hs_ring_walk hs_ring_begin(hs_int tet, hs_uint e) {
  hs_ring_walk w;
  w.tet = tet;
  w.labels = HS_EDGE_TUPLE_INDEX[e];
  w.from_tet = tet;
  w.from_labels = w.labels;
  w.backward = 0u;
  w.sign = 1.0f;
  return w;
}

/* The local edge of w.tet that the walk goes round. */
HS_INLINE hs_uint hs_ring_edge(const hs_ring_walk* w) { return HS_LABELS_EDGE[w->labels]; }

/* Moves to the next tetrahedron around the edge, reading the gluing word of facet f of
 * tetrahedron u at words[stride u + f] (the device form of the gluings: stride 4 for the
 * resident array, larger where a slice keeps them inside a wider record, common/slice.h).
 * Returns 1 when w->tet is a new tetrahedron of the ring, 0 when the walk is over: back at the
 * start of a closed ring, or at the second end of an open one. */
HS_INLINE hs_uint hs_ring_step_in(hs_ring_walk* w, HS_GLOBAL const hs_uint* words, hs_uint stride) {
  /* One read of the gluing word of facet p3 (tnext on the device form, tabulated). */
  hs_uint word = words[stride * (hs_uint)w->tet + HS_LABELS_FACET[w->labels]];
  if (word != HS_GLUE_BOUNDARY) {
    const hs_int next_tet = (hs_int)(word >> 5);
    const hs_uint next_labels = HS_TNEXT_BY_INDEX[w->labels][word & 31u];
    if (!w->backward && next_tet == w->from_tet && next_labels == w->from_labels) return 0u;
    w->sign = ((HS_PERM_EVEN_MASK >> (word & 31u)) & 1u) ? -w->sign : w->sign;
    w->tet = next_tet;
    w->labels = next_labels;
    return 1u;
  }
  if (w->backward) return 0u;
  /* The first end of an open ring: turn back, and step across the start's other facet (the
   * start's labels with p2 and p3 swapped). */
  w->backward = 1u;
  w->tet = w->from_tet;
  w->labels = w->from_labels ^ 1u;
  w->sign = 1.0f;
  word = words[stride * (hs_uint)w->tet + HS_LABELS_FACET[w->labels]];
  if (word == HS_GLUE_BOUNDARY) return 0u; /* the start is the whole path */
  w->tet = (hs_int)(word >> 5);
  w->labels = HS_TNEXT_BY_INDEX[w->labels][word & 31u];
  w->sign = ((HS_PERM_EVEN_MASK >> (word & 31u)) & 1u) ? -1.0f : 1.0f;
  return 1u;
}

/* The same over the resident gluings (four words per tetrahedron). */
HS_INLINE hs_uint hs_ring_step(hs_ring_walk* w, HS_GLOBAL const hs_uint* glue) { return hs_ring_step_in(w, glue, 4u); }

#endif
