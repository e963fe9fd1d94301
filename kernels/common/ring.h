/* The walk around an edge: from a cell-tuple whose edge p0p1 is the edge, tnext until the walk
 * is back at its start (a closed ring). On a boundary edge the ring is a path: when the walk
 * steps off a boundary facet it goes back to its start and walks the other way (labels p2
 * and p3 of the start swapped, so tnext crosses the start's other facet on the edge) to the
 * path's other end; every tetrahedron of the path is visited once (docs/DESIGN.md,
 * "Cell-tuples and tnext"). One helper for every walker: the router's messages and the
 * host's search for edge owners.
 *
 *   hs_ring_walk w = hs_ring_begin(t, HS_EDGE_TUPLE[e]);
 *   do { visit(w.at); } while (hs_ring_step(&w, glue));
 *
 * The walk is tnext's orbit on the flags of the edge; on a complex that passed the engine's
 * structural check (every gluing reciprocal and consistent) it is a cycle whose length is the
 * edge's degree, which the engine measures at upload to bound every walk.
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_RING_H
#define HS_KERNELS_COMMON_RING_H

#include "common/cell_tuple.h"
#include "common/tables.h"

typedef struct {
  hs_cell_tuple at;    /* the tetrahedron and labels the walk is at */
  hs_cell_tuple from;  /* where it started */
  hs_uint backward;    /* 1 once an open ring's walk has turned back at a boundary facet */
  float sign;          /* +1 where `at` is oriented like the start, -1 across an odd number of
                          even gluings (non-orientable complexes only) */
} hs_ring_walk;

HS_INLINE hs_ring_walk hs_ring_begin(hs_int tet, hs_uint labels) {
  hs_ring_walk w;
  w.at.tet = tet;
  w.at.perm = labels;
  w.from = w.at;
  w.backward = 0u;
  w.sign = 1.0f;
  return w;
}

/* Labels with p2 and p3 swapped: the same edge, walked the other way. */
HS_INLINE hs_uint hs_swap_p2_p3(hs_uint labels) {
  return hs_perm_make(hs_perm_image(labels, 0u), hs_perm_image(labels, 1u), hs_perm_image(labels, 3u),
                      hs_perm_image(labels, 2u));
}

/* Moves to the next tetrahedron around the edge, reading the gluing word of facet f of
 * tetrahedron u at words[stride u + f] (the device form of the gluings: stride 4 for the
 * resident array, larger where a slice keeps them inside a wider record). Returns 1 when
 * w->at is a new tetrahedron of the ring, 0 when the walk is over: back at the start of a
 * closed ring, or at the second end of an open one. */
HS_INLINE hs_uint hs_ring_step_in(hs_ring_walk* w, HS_GLOBAL const hs_uint* words, hs_uint stride) {
  /* One read of the gluing word of facet p3 (tnext on the device form, spelled out). */
  hs_uint word = words[stride * (hs_uint)w->at.tet + hs_perm_image(w->at.perm, 3u)];
  if (word != HS_GLUE_BOUNDARY) {
    hs_cell_tuple next;
    next.tet = (hs_int)(word >> 5);
    next.perm = hs_tnext_labels(w->at.perm, HS_PERM_BY_INDEX[word & 31u]);
    if (!w->backward && next.tet == w->from.tet && next.perm == w->from.perm) return 0u;
    w->sign = ((HS_PERM_EVEN_MASK >> (word & 31u)) & 1u) ? -w->sign : w->sign;
    w->at = next;
    return 1u;
  }
  if (w->backward) return 0u;
  /* The first end of an open ring: turn back, and step across the start's other facet. */
  w->backward = 1u;
  w->at.tet = w->from.tet;
  w->at.perm = hs_swap_p2_p3(w->from.perm);
  w->sign = 1.0f;
  word = words[stride * (hs_uint)w->at.tet + hs_perm_image(w->at.perm, 3u)];
  if (word == HS_GLUE_BOUNDARY) return 0u; /* the start is the whole path */
  w->at.tet = (hs_int)(word >> 5);
  w->at.perm = hs_tnext_labels(w->at.perm, HS_PERM_BY_INDEX[word & 31u]);
  w->sign = ((HS_PERM_EVEN_MASK >> (word & 31u)) & 1u) ? -1.0f : 1.0f;
  return 1u;
}

/* The same over the resident gluings (four words per tetrahedron). */
HS_INLINE hs_uint hs_ring_step(hs_ring_walk* w, HS_GLOBAL const hs_uint* glue) { return hs_ring_step_in(w, glue, 4u); }

/* The local edge p0p1 of a cell-tuple's labels. */
HS_INLINE hs_uint hs_tuple_edge(hs_uint labels) {
  return HS_EDGE_OF[hs_perm_image(labels, 0u)][hs_perm_image(labels, 1u)];
}

#endif
