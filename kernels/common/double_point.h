/* Double points of an immersed complex: pairs of tetrahedra that share no vertex and whose
 * images in R^4 meet (docs/DESIGN.md, "Self-intersections"). For a generic immersion of a
 * 3-manifold in R^4 each such pair meets in a convex polygon (3 + 3 - 4 = 2), and the polygons
 * tile the double-point surface.
 *
 * Candidates come from a tree of boxes over the tetrahedra in the complex's (spatial) order,
 * built on the host (engine/double_points.h): one virtual processor per leaf of the tree walks it
 * for the leaf's tetrahedra and meets every B > A whose box overlaps A's, so each pair is met
 * once. (A uniform grid
 * was tried first: the curvature-graded meshes put thousands of small tetrahedra in the cells
 * that a few large ones need, and the pairs per cell grow as the square.)
 *
 * The polygon's vertices are where a k-face of one tetrahedron meets an l-face of the other,
 * k + l = 4: an edge and a tetrahedron, or two triangles. Each is decided and computed from the
 * two faces alone, their vertices in global id order (the pair with the lower ids first for two
 * triangles), so every pair of tetrahedra around that meeting computes the same bits and the
 * polygons of neighbouring pairs share their vertices exactly: a vertex is keyed by its two
 * faces, and the double-point surface is welded by key, not by distance.
 *
 * Valid in C++17 and OpenCL C; arithmetic spelled out (common/portable.h), so both paths find
 * the same pairs and the same points. */
#ifndef HS_KERNELS_COMMON_DOUBLE_POINT_H
#define HS_KERNELS_COMMON_DOUBLE_POINT_H

#include "common/vec4.h"

/* The most vertices a polygon can have: its edges lie on the 4 + 4 facets of the two. */
#define HS_DP_MAX_VERTICES 8
/* A vertex key: the vertex ids of an edge and the index of a tetrahedron, or the vertex ids of
 * two triangles (HS_DP_KEY_TRIANGLES in the last-but-three slot marks the kind). */
#define HS_DP_KEY_WORDS 6
#define HS_DP_KEY_EDGE_TET (-1)

/* The tree of boxes: a complete binary tree in heap order (node 1 the root, node i's children
 * 2i and 2i + 1) over `leaves` (a power of two) leaves, leaf j (node leaves + j) the box of
 * tetrahedra HS_DP_LEAF j .. HS_DP_LEAF (j + 1) - 1 in the complex's order. The complex is
 * spatially ordered (mesh/meshing/spatial_order.h), so a node's tetrahedra lie close together
 * and its box is tight; an empty leaf has an empty box (lo > hi). Passed by value. */
#define HS_DP_LEAF 16
#define HS_DP_STACK 40
typedef struct {
  hs_uint leaves;
} hs_dp_tree;

HS_INLINE int hs_dp_boxes_overlap(hs_float4 lo_a, hs_float4 hi_a, hs_float4 lo_b, hs_float4 hi_b) {
  return lo_a.x <= hi_b.x && lo_b.x <= hi_a.x && lo_a.y <= hi_b.y && lo_b.y <= hi_a.y && lo_a.z <= hi_b.z &&
         lo_b.z <= hi_a.z && lo_a.w <= hi_b.w && lo_b.w <= hi_a.w;
}

HS_INLINE int hs_dp_share_vertex(hs_int4 a, hs_int4 b) {
  const hs_int x[4] = {a.x, a.y, a.z, a.w}, y[4] = {b.x, b.y, b.z, b.w};
  int s = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) s |= x[i] == y[j];
  return s;
}

HS_INLINE float hs_dp_max_abs4(hs_float4 v) {
  return HS_FMAX(HS_FMAX(HS_FABS(v.x), HS_FABS(v.y)), HS_FMAX(HS_FABS(v.z), HS_FABS(v.w)));
}

/* Whether the hyperplane of tetrahedron a (through a[0], normal na) has all four vertices of b
 * strictly on one side, by a margin of 1e-4 of |na| times b's distance from a[0] in the max
 * norm: a hundred times float's rounding of the side values, so a pair it separates has no
 * vertex that any other pair could find (the exact tests below decide everything else). */
HS_INLINE int hs_dp_separated_by(const hs_float4* a, hs_float4 na, const hs_float4* b) {
  const float nn = HS_SQRT(hs_dot4(na, na));
  int above = 1, below = 1;
  for (int i = 0; i < 4; ++i) {
    const hs_float4 d = b[i] - a[0];
    const float s = hs_dot4(na, d), tol = 1e-4f * nn * hs_dp_max_abs4(d);
    above &= s > tol;
    below &= s < -tol;
  }
  return above | below;
}

/* det(c0, c1, c2, c3) of four column vectors, by 2x2 minors of the top and bottom rows. */
HS_INLINE float hs_dp_det4(hs_float4 c0, hs_float4 c1, hs_float4 c2, hs_float4 c3) {
  const float a01 = c0.x * c1.y - c1.x * c0.y, a02 = c0.x * c2.y - c2.x * c0.y, a03 = c0.x * c3.y - c3.x * c0.y;
  const float a12 = c1.x * c2.y - c2.x * c1.y, a13 = c1.x * c3.y - c3.x * c1.y, a23 = c2.x * c3.y - c3.x * c2.y;
  const float b01 = c0.z * c1.w - c1.z * c0.w, b02 = c0.z * c2.w - c2.z * c0.w, b03 = c0.z * c3.w - c3.z * c0.w;
  const float b12 = c1.z * c2.w - c2.z * c1.w, b13 = c1.z * c3.w - c3.z * c1.w, b23 = c2.z * c3.w - c3.z * c2.w;
  return a01 * b23 - a02 * b13 + a03 * b12 + a12 * b03 - a13 * b02 + a23 * b01;
}

/* Solves [c0 c1 c2 c3] u = r by Cramer's rule, scaled: returns det and writes the numerators,
 * both negated when det < 0, so u = num / det with det > 0 (0: singular, no solution). */
HS_INLINE float hs_dp_solve4(hs_float4 c0, hs_float4 c1, hs_float4 c2, hs_float4 c3, hs_float4 r, float* num) {
  float det = hs_dp_det4(c0, c1, c2, c3);
  num[0] = hs_dp_det4(r, c1, c2, c3);
  num[1] = hs_dp_det4(c0, r, c2, c3);
  num[2] = hs_dp_det4(c0, c1, r, c3);
  num[3] = hs_dp_det4(c0, c1, c2, r);
  if (det < 0.0f) {
    det = -det;
    for (int i = 0; i < 4; ++i) num[i] = -num[i];
  }
  return det;
}

/* Where edge (p0, p1) meets tetrahedron (q0..q3), each in global id order: 1 and the point
 * when the edge's interior crosses the tetrahedron's interior, else 0. */
HS_INLINE int hs_dp_edge_tet(hs_float4 p0, hs_float4 p1, hs_float4 q0, hs_float4 q1, hs_float4 q2, hs_float4 q3,
                             hs_float4* x) {
  float u[4];
  const hs_float4 d = p1 - p0;
  const float det = hs_dp_solve4(d, q0 - q1, q0 - q2, q0 - q3, q0 - p0, u);
  if (!(det > 0.0f) || !(u[0] > 0.0f) || !(u[0] < det) || !(u[1] > 0.0f) || !(u[2] > 0.0f) || !(u[3] > 0.0f) ||
      !(u[1] + u[2] + u[3] < det))
    return 0;
  *x = p0 + d * (u[0] / det);
  return 1;
}

/* Where triangle (a0, a1, a2) meets triangle (b0, b1, b2), each in global id order, the first
 * with the lower ids: 1 and the point when their interiors cross, else 0. */
HS_INLINE int hs_dp_triangle_triangle(hs_float4 a0, hs_float4 a1, hs_float4 a2, hs_float4 b0, hs_float4 b1,
                                      hs_float4 b2, hs_float4* x) {
  float u[4];
  const hs_float4 da1 = a1 - a0, da2 = a2 - a0;
  const float det = hs_dp_solve4(da1, da2, b0 - b1, b0 - b2, b0 - a0, u);
  if (!(det > 0.0f) || !(u[0] > 0.0f) || !(u[1] > 0.0f) || !(u[0] + u[1] < det) || !(u[2] > 0.0f) ||
      !(u[3] > 0.0f) || !(u[2] + u[3] < det))
    return 0;
  *x = a0 + da1 * (u[0] / det) + da2 * (u[1] / det);
  return 1;
}

/* Sorts four vertex ids with their positions into increasing id order. */
HS_INLINE void hs_dp_sort4(hs_int* id, hs_float4* x) {
  for (int i = 1; i < 4; ++i)
    for (int j = i; j > 0 && id[j] < id[j - 1]; --j) {
      const hs_int t = id[j];
      id[j] = id[j - 1];
      id[j - 1] = t;
      const hs_float4 y = x[j];
      x[j] = x[j - 1];
      x[j - 1] = y;
    }
}

/* The local edges (pairs of labels, increasing) and triangles (the label left out) of a
 * tetrahedron whose labels are in increasing id order. */
HS_CONSTANT hs_uchar HS_DP_EDGE[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

/* A pseudo-angle of (x, y) in [0, 4): monotone in the true angle, exact arithmetic only (no
 * atan2, whose last bits differ between the device and the host). */
HS_INLINE float hs_dp_pseudo_angle(float x, float y) {
  const float m = HS_FABS(x) + HS_FABS(y);
  const float r = m > 0.0f ? y / m : 0.0f;
  return x >= 0.0f ? (y >= 0.0f ? r : 4.0f + r) : 2.0f - r;
}

/* The polygon where tetrahedra ta and tb (vertex ids ia, ib; sharing none) meet: its vertices
 * in cyclic order in xs (at most HS_DP_MAX_VERTICES) with their keys in keys
 * (HS_DP_KEY_WORDS each); returns their count, 0 when the two do not meet (or meet in fewer
 * than three points, which a generic pair does not). */
HS_INLINE hs_uint hs_dp_polygon(hs_int ta, hs_int4 ia, hs_int tb, hs_int4 ib, HS_GLOBAL const hs_float4* pos,
                                hs_float4* xs, hs_int* keys) {
  hs_int id[2][4] = {{ia.x, ia.y, ia.z, ia.w}, {ib.x, ib.y, ib.z, ib.w}};
  hs_float4 x[2][4];
  for (int s = 0; s < 2; ++s) {
    for (int i = 0; i < 4; ++i) x[s][i] = pos[id[s][i]];
    hs_dp_sort4(id[s], x[s]);
  }
  const hs_int tet[2] = {ta, tb};
  /* A cheap gate before each exact test: the side of every vertex of one tetrahedron of the
   * other's hyperplane, +1 or -1 beyond hs_dp_separated_by's margin, else 0. A face wholly on
   * one side cannot meet the other tetrahedron; the margin keeps the gate from turning away
   * any meeting that the exact tests (of any pair around it) would find. */
  int side[2][4];
  for (int s = 0; s < 2; ++s) {
    const hs_float4* o = x[1 - s];
    const hs_float4 no = hs_tet_normal4(o[0], o[1], o[2], o[3]);
    const float nn = HS_SQRT(hs_dot4(no, no));
    for (int i = 0; i < 4; ++i) {
      const hs_float4 d = x[s][i] - o[0];
      const float v = hs_dot4(no, d), tol = 1e-4f * nn * hs_dp_max_abs4(d);
      side[s][i] = v > tol ? 1 : (v < -tol ? -1 : 0);
    }
  }
  hs_uint n = 0u;
  /* An edge of one with the other tetrahedron. */
  for (int s = 0; s < 2; ++s)
    for (int e = 0; e < 6; ++e) {
      const int i = HS_DP_EDGE[e][0], j = HS_DP_EDGE[e][1];
      if (side[s][i] != 0 && side[s][i] == side[s][j]) continue;
      hs_float4 p;
      if (n < HS_DP_MAX_VERTICES &&
          hs_dp_edge_tet(x[s][i], x[s][j], x[1 - s][0], x[1 - s][1], x[1 - s][2], x[1 - s][3], &p)) {
        hs_int* k = keys + HS_DP_KEY_WORDS * n;
        k[0] = id[s][i];
        k[1] = id[s][j];
        k[2] = HS_DP_KEY_EDGE_TET;
        k[3] = tet[1 - s];
        k[4] = -1;
        k[5] = -1;
        xs[n++] = p;
      }
    }
  /* A triangle of each (the one whose sorted ids come first leads). */
  for (int fa = 0; fa < 4; ++fa)
    for (int fb = 0; fb < 4; ++fb) {
      int sa = 0, sb = 0;
      for (int i = 0; i < 4; ++i) {
        if (i != fa) sa += side[0][i];
        if (i != fb) sb += side[1][i];
      }
      if (sa == 3 || sa == -3 || sb == 3 || sb == -3) continue;
      hs_int ta3[3], tb3[3];
      hs_float4 xa[3], xb[3];
      int m = 0;
      for (int i = 0; i < 4; ++i)
        if (i != fa) { ta3[m] = id[0][i]; xa[m++] = x[0][i]; }
      m = 0;
      for (int i = 0; i < 4; ++i)
        if (i != fb) { tb3[m] = id[1][i]; xb[m++] = x[1][i]; }
      const int a_first = ta3[0] < tb3[0] || (ta3[0] == tb3[0] && (ta3[1] < tb3[1] || (ta3[1] == tb3[1] && ta3[2] < tb3[2])));
      hs_float4 p;
      const int hit = a_first ? hs_dp_triangle_triangle(xa[0], xa[1], xa[2], xb[0], xb[1], xb[2], &p)
                              : hs_dp_triangle_triangle(xb[0], xb[1], xb[2], xa[0], xa[1], xa[2], &p);
      if (hit && n < HS_DP_MAX_VERTICES) {
        hs_int* k = keys + HS_DP_KEY_WORDS * n;
        for (int i = 0; i < 3; ++i) {
          k[i] = a_first ? ta3[i] : tb3[i];
          k[3 + i] = a_first ? tb3[i] : ta3[i];
        }
        xs[n++] = p;
      }
    }
  if (n < 3u) return 0u;
  /* Cyclic order: pseudo-angles about the centroid in the polygon's plane, spanned by the
   * first vertex's direction and the direction farthest from it. */
  hs_float4 c = xs[0];
  for (hs_uint i = 1u; i < n; ++i) c = c + xs[i];
  c = c * (1.0f / (float)n);
  const hs_float4 u = xs[0] - c;
  const float uu = hs_dot4(u, u);
  hs_float4 v = HS_F4(0.0f, 0.0f, 0.0f, 0.0f);
  float best = -1.0f;
  for (hs_uint i = 1u; i < n; ++i) {
    const hs_float4 d = xs[i] - c;
    const hs_float4 o = d - u * (hs_dot4(d, u) / uu);
    const float oo = hs_dot4(o, o);
    if (oo > best) { best = oo; v = o; }
  }
  float ang[HS_DP_MAX_VERTICES];
  for (hs_uint i = 0u; i < n; ++i) {
    const hs_float4 d = xs[i] - c;
    ang[i] = i == 0u ? 0.0f : hs_dp_pseudo_angle(hs_dot4(d, u), hs_dot4(d, v));
  }
  for (hs_uint i = 1u; i < n; ++i)
    for (hs_uint j = i; j > 0u && ang[j] < ang[j - 1u]; --j) {
      const float a = ang[j];
      ang[j] = ang[j - 1u];
      ang[j - 1u] = a;
      const hs_float4 y = xs[j];
      xs[j] = xs[j - 1u];
      xs[j - 1u] = y;
      for (int w = 0; w < HS_DP_KEY_WORDS; ++w) {
        const hs_int t = keys[HS_DP_KEY_WORDS * j + w];
        keys[HS_DP_KEY_WORDS * j + w] = keys[HS_DP_KEY_WORDS * (j - 1u) + w];
        keys[HS_DP_KEY_WORDS * (j - 1u) + w] = t;
      }
    }
  return n;
}

/* The dual frame of a tetrahedron x[0..3] with 4-normal n: rows r[0..2] with
 * r[i] . (x[j + 1] - x[0]) = delta_ij and r . n = 0, so that a point p of its hyperplane has
 * barycentric coordinates r[i] . (p - x[0]) (i = 0, 1, 2, for x[1..3]) and one minus their sum
 * (for x[0]). */
HS_INLINE void hs_dp_dual_frame(const hs_float4* x, hs_float4 n, hs_float4* r) {
  const hs_float4 e[3] = {x[1] - x[0], x[2] - x[0], x[3] - x[0]};
  const hs_float4 zero = HS_F4(0.0f, 0.0f, 0.0f, 0.0f);
  for (int i = 0; i < 3; ++i) {
    const hs_float4 c = hs_tet_normal4(zero, e[(i + 1) % 3], e[(i + 2) % 3], n);
    const float d = hs_dot4(c, e[i]);
    r[i] = d != 0.0f ? c * (1.0f / d) : zero;
  }
}

/* A cheap test that tetrahedron b misses tetrahedron a (x, n, dual frame r): b's section by
 * a's hyperplane (the points where b's edges cross it) lies wholly outside one facet of a, by a
 * margin of 1e-3 in barycentric terms. Only turns away pairs that cannot meet; the exact
 * tests decide the rest. */
HS_INLINE int hs_dp_section_misses(const hs_float4* x, hs_float4 n, const hs_float4* r, const hs_float4* y) {
  float s[4];
  for (int k = 0; k < 4; ++k) s[k] = hs_dot4(n, y[k] - x[0]);
  int out0 = 1, out1 = 1, out2 = 1, out3 = 1, any = 0;
  for (int e = 0; e < 6; ++e) {
    const int k = HS_DP_EDGE[e][0], l = HS_DP_EDGE[e][1];
    if ((s[k] >= 0.0f) == (s[l] >= 0.0f)) continue;
    const hs_float4 p = y[k] + (y[l] - y[k]) * (s[k] / (s[k] - s[l])) - x[0];
    const float l1 = hs_dot4(r[0], p), l2 = hs_dot4(r[1], p), l3 = hs_dot4(r[2], p);
    const float l0 = 1.0f - l1 - l2 - l3;
    out0 &= l0 < -1e-3f;
    out1 &= l1 < -1e-3f;
    out2 &= l2 < -1e-3f;
    out3 &= l3 < -1e-3f;
    any = 1;
  }
  return !any || out0 || out1 || out2 || out3;
}

/* What a pair a < b with overlapping boxes is: 0, not a candidate (a shared vertex, or either
 * hyperplane separates the other); 1, a candidate that does not meet; 2, a hit (hs_dp_polygon
 * finds a polygon). xa, na, ra: a's corners, 4-normal and dual frame, which the caller computes
 * once per a. The one definition the tree's walk and the brute-force check share. */
HS_INLINE int hs_dp_classify_pair(hs_int a, hs_int4 ia, const hs_float4* xa, hs_float4 na, const hs_float4* ra, hs_int b,
                                  hs_int4 ib, HS_GLOBAL const hs_float4* pos) {
  if (hs_dp_share_vertex(ia, ib)) return 0;
  const hs_float4 xb[4] = {pos[ib.x], pos[ib.y], pos[ib.z], pos[ib.w]};
  if (hs_dp_separated_by(xa, na, xb) || hs_dp_separated_by(xb, hs_tet_normal4(xb[0], xb[1], xb[2], xb[3]), xa)) return 0;
  if (hs_dp_section_misses(xa, na, ra, xb)) return 1;
  hs_float4 px[HS_DP_MAX_VERTICES];
  hs_int pk[HS_DP_MAX_VERTICES * HS_DP_KEY_WORDS];
  return hs_dp_polygon(a, ia, b, ib, pos, px, pk) > 0u ? 2 : 1;
}

/* The double points of leaf j's tetrahedra: one walk of the tree for the whole leaf, from the
 * root into the nodes whose box overlaps the leaf's and that hold a leaf j2 >= j; at each such
 * leaf, each a of leaf j whose box overlaps j2's meets every b > a of j2. A candidate is a b > a
 * whose box overlaps a's, that shares no vertex with a and that neither hyperplane separates;
 * it is a hit when the two meet (hs_dp_polygon). Writes the count of candidates to
 * *candidates and the first `capacity` hits as (a, b) to hit_a, hit_b (in walk order: by j2,
 * then a, then b); returns the count of hits (which may exceed capacity: the caller walks
 * again with room for them all). One walk per leaf rather than per tetrahedron: the node tests
 * are most of a walk, and a leaf's tetrahedra share them. */
HS_INLINE hs_uint hs_dp_search_leaf(hs_uint j, hs_uint T, HS_GLOBAL const hs_int4* tets, HS_GLOBAL const hs_float4* pos,
                                    HS_GLOBAL const hs_float4* box, HS_GLOBAL const hs_float4* node_box, hs_dp_tree tree,
                                    hs_uint capacity, HS_GLOBAL hs_int* hit_a, HS_GLOBAL hs_int* hit_b,
                                    HS_GLOBAL hs_uint* candidates) {
  const hs_uint leaf = tree.leaves + j;
  const hs_float4 llo = node_box[2u * leaf], lhi = node_box[2u * leaf + 1u];
  const hs_uint a0 = j * HS_DP_LEAF;
  hs_uint na_count = 0u;
  hs_int4 ia[HS_DP_LEAF];
  hs_float4 alo[HS_DP_LEAF], ahi[HS_DP_LEAF], xa[HS_DP_LEAF][4], na[HS_DP_LEAF], ra[HS_DP_LEAF][3];
  for (hs_uint k = 0u; k < HS_DP_LEAF && a0 + k < T; ++k) {
    ia[k] = tets[a0 + k];
    alo[k] = box[2u * (a0 + k)];
    ahi[k] = box[2u * (a0 + k) + 1u];
    xa[k][0] = pos[ia[k].x];
    xa[k][1] = pos[ia[k].y];
    xa[k][2] = pos[ia[k].z];
    xa[k][3] = pos[ia[k].w];
    na[k] = hs_tet_normal4(xa[k][0], xa[k][1], xa[k][2], xa[k][3]);
    hs_dp_dual_frame(xa[k], na[k], ra[k]);
    ++na_count;
  }
  hs_uint count = 0u, found = 0u;
  if (na_count == 0u) {
    *candidates = 0u;
    return 0u;
  }
  hs_uint stack[HS_DP_STACK];
  hs_uint top = 0u;
  stack[top++] = 1u;
  while (top > 0u) {
    const hs_uint node = stack[--top];
    if (!hs_dp_boxes_overlap(llo, lhi, node_box[2u * node], node_box[2u * node + 1u])) continue;
    /* The leaves under node: depth d = floor(log2 node), span leaves >> d. */
    const hs_uint d = 31u - HS_CLZ(node);
    const hs_uint span = tree.leaves >> d, first = (node - (1u << d)) * span;
    if (first + span <= j) continue; /* holds no leaf j2 >= j */
    if (span > 1u) {
      /* The right child first onto the stack, so the left one (lower leaves) is walked first. */
      stack[top++] = 2u * node + 1u;
      stack[top++] = 2u * node;
      continue;
    }
    const hs_uint j2 = node - tree.leaves;
    const hs_float4 blo = node_box[2u * node], bhi = node_box[2u * node + 1u];
    for (hs_uint k = 0u; k < na_count; ++k) {
      const hs_uint a = a0 + k;
      if (!hs_dp_boxes_overlap(alo[k], ahi[k], blo, bhi)) continue;
      for (hs_uint b = j2 * HS_DP_LEAF; b < (j2 + 1u) * HS_DP_LEAF && b < T; ++b) {
        if (b <= a) continue;
        if (!hs_dp_boxes_overlap(alo[k], ahi[k], box[2u * b], box[2u * b + 1u])) continue;
        const int kind = hs_dp_classify_pair((hs_int)a, ia[k], xa[k], na[k], ra[k], (hs_int)b, tets[b], pos);
        if (kind == 0) continue;
        ++count;
        if (kind == 1) continue;
        if (found < capacity) {
          hit_a[found] = (hs_int)a;
          hit_b[found] = (hs_int)b;
        }
        ++found;
      }
    }
  }
  *candidates = count;
  return found;
}

#endif
