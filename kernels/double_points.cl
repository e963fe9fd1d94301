/* The self-check: double points of the resident complex (docs/DESIGN.md, "Self-intersections"),
 * in two steps. The tree of boxes is built on the host (engine/double_points.h); these kernels
 * only read it. The host launches each kernel through its typed signature
 * (double_points_signatures.h). */
#include "common/double_point.h"

/* One work-item per leaf j < L of the tree: the walk of common/double_point.h
 * (hs_dp_search_leaf) for the leaf's tetrahedra, each candidate tested exactly on the spot.
 * Reads tets, pos, box (lo, hi per tetrahedron) and the tree's node_box; writes candidates[j],
 * found[j] (the hits, which may exceed capacity: the host finishes those leaves) and the first
 * `capacity` hits (a, b) to hit_a, hit_b [capacity j ..). Global size: L, padded. */
__kernel void dp_search(const uint T, const uint L, __global const int4* tets, __global const float4* pos,
                        __global const float4* box, __global const float4* node_box, const hs_dp_tree tree,
                        const uint capacity, __global uint* candidates, __global uint* found, __global int* hit_a,
                        __global int* hit_b) {
  const uint j = get_global_id(0);
  if (j < L)
    found[j] = hs_dp_search_leaf(j, T, tets, pos, box, node_box, tree, capacity, hit_a + capacity * j,
                                 hit_b + capacity * j, candidates + j);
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
