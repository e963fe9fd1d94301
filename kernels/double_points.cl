/* The self-check: double points of the resident complex (docs/DESIGN.md, "Self-intersections"),
 * in two steps. The tree of boxes is built on the host (engine/double_points.h); these kernels
 * only read it. The host launches each kernel through its typed signature
 * (double_points_signatures.h). */
#include "common/double_point.h"

/* One work-item per tetrahedron a < T: the walk of common/double_point.h (hs_dp_search), each
 * candidate tested exactly on the spot. Reads tets, pos, box (lo, hi per tetrahedron) and the
 * tree's node_box; writes candidates[a], found[a] (the hits, which may exceed capacity: the
 * host finishes those tetrahedra) and the first `capacity` partners b to hits[capacity a ..).
 * Global size: T, padded. */
__kernel void dp_search(const uint T, __global const int4* tets, __global const float4* pos,
                        __global const float4* box, __global const float4* node_box, const hs_dp_tree tree,
                        const uint capacity, __global uint* candidates, __global uint* found, __global int* hits) {
  const uint a = get_global_id(0);
  if (a < T)
    found[a] = hs_dp_search((int)a, T, tets, pos, box, node_box, tree, capacity, hits + capacity * a, candidates + a);
}

/* One work-item per hit i < P: the polygon where tetrahedra owner[i] and partner[i] meet.
 * Writes nvert[i], its vertices to xs[8 i ..) and their keys to keys[48 i ..). Global size: P,
 * padded. */
__kernel void dp_polygon(const uint P, __global const int* owner, __global const int* partner,
                         __global const int4* tets, __global const float4* pos, __global uchar* nvert,
                         __global float4* xs, __global int* keys) {
  const uint i = get_global_id(0);
  if (i >= P) return;
  const int a = owner[i], b = partner[i];
  float4 x[HS_DP_MAX_VERTICES];
  int k[HS_DP_MAX_VERTICES * HS_DP_KEY_WORDS];
  const uint n = hs_dp_polygon(a, tets[a], b, tets[b], pos, x, k);
  nvert[i] = (uchar)n;
  for (uint j = 0; j < n; ++j) xs[HS_DP_MAX_VERTICES * i + j] = x[j];
  for (uint j = 0; j < n * HS_DP_KEY_WORDS; ++j) keys[HS_DP_MAX_VERTICES * HS_DP_KEY_WORDS * i + j] = k[j];
}
