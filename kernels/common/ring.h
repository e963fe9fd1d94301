/* The walk around an edge: from a cell-tuple whose edge p0p1 is the edge, tnext until the walk
 * is back at its start (a closed ring) or steps off a boundary facet. One helper for every
 * walker: the router's messages and the host's search for edge owners.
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
} hs_ring_walk;

HS_INLINE hs_ring_walk hs_ring_begin(hs_int tet, hs_uint labels) {
  hs_ring_walk w;
  w.at.tet = tet;
  w.at.perm = labels;
  w.from = w.at;
  return w;
}

/* Moves to the next tetrahedron around the edge (device form of the gluings). Returns 1 when
 * w->at is a new tetrahedron of the ring, 0 when the walk is over. */
HS_INLINE hs_uint hs_ring_step(hs_ring_walk* w, HS_GLOBAL const hs_uint* glue) {
  w->at = hs_tnext_glued(w->at, glue);
  return (w->at.tet < 0 || (w->at.tet == w->from.tet && w->at.perm == w->from.perm)) ? 0u : 1u;
}

/* The local edge p0p1 of a cell-tuple's labels. */
HS_INLINE hs_uint hs_tuple_edge(hs_uint labels) {
  return HS_EDGE_OF[hs_perm_image(labels, 0u)][hs_perm_image(labels, 1u)];
}

#endif
