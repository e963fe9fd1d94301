/* Critical points of a height function: one work-item per vertex reads its lower link
 * (docs/DESIGN.md, "The topology timeline"). The heights come from slice.cl's vertex_side
 * with offset 0, so they are the very values the slices compare; the host launches this
 * kernel through its typed signature (critical_signatures.h). */
#include "common/lower_link.h"

/* One work-item per vertex v < V. Reads star_begin[V + 1], star (its corners), tets, glue and
 * h[V]; writes code[v], the link code of v, with at most `capacity` (<= HS_LINK_CAPACITY) link
 * vertices held in private memory: a larger link gets HS_LINK_OVERFLOW and the host finishes
 * it. Global size: V, padded. */
__kernel void vertex_link(const uint V, const int capacity, __global const uint* star_begin,
                          __global const uint* star, __global const int4* tets, __global const uint* glue,
                          __global const float* h, __global uint* code) {
  const uint v = get_global_id(0);
  if (v >= V) return;
  int ids[HS_LINK_CAPACITY], parent[HS_LINK_CAPACITY];
  uchar flags[HS_LINK_CAPACITY];
  code[v] = hs_vertex_link((int)v, star_begin, star, tets, glue, h, min(capacity, HS_LINK_CAPACITY), ids, parent,
                           flags);
}
