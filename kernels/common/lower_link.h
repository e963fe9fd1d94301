/* Lower links: whether a vertex is a critical point of the height h = n.x, read off its link
 * (docs/DESIGN.md, "The topology timeline"). One virtual processor per vertex.
 *
 * The link of a vertex v is the triangulated sphere (a disc on the boundary) of the far facets
 * of the tetrahedra around v. Its lower link K- is the full subcomplex on the neighbours below
 * v, its upper link K+ the one on the neighbours above; ties in h are broken by vertex id
 * (simulation of simplicity), so every neighbour is one or the other. What the timeline needs
 * of K- follows from four counts, computed here by a union-find over the link's vertices:
 *
 *   a       components of K-              b      components of K+
 *   b_free  components of K+ that miss the link's boundary circle C (boundary vertices)
 *   m       edges of C with one end below and one above (twice the arcs of K- on C)
 *
 * For an interior vertex K+ is the complement of K- up to homotopy, so (Alexander duality)
 * the reduced Betti numbers of K- are b0 = a - 1, b1 = b - 1 (both non-empty), with the empty
 * K- (a minimum) and the whole sphere (a maximum) apart. On the boundary b1 = b_free instead,
 * and the boundary part K- n C is m/2 arcs, the whole circle or nothing. The host decodes the
 * counts (host/engine/critical.h).
 *
 * Valid in C++17 and OpenCL C. */
#ifndef HS_KERNELS_COMMON_LOWER_LINK_H
#define HS_KERNELS_COMMON_LOWER_LINK_H

#include "common/tnext.h"
#include "common/portable.h"

/* The link code of one vertex: a in bits 0-7, b in 8-15, m in 16-23, b_free in 24-29 (each
 * saturating), HS_LINK_BOUNDARY when v is on the boundary, HS_LINK_OVERFLOW when its link has
 * more vertices than the scratch holds (nothing else is then set: the caller computes that
 * vertex again with more scratch). */
#define HS_LINK_BOUNDARY 0x40000000u
#define HS_LINK_OVERFLOW 0x80000000u
/* Link vertices a work-item holds in private memory. A vertex of a Delaunay mesh has about
 * fifteen; more are handled by the host (host/engine/critical.h). */
#define HS_LINK_CAPACITY 128

#define HS_LINK_LOWER 1u
#define HS_LINK_ON_C 2u
#define HS_LINK_TOUCHES_C 4u

/* Whether u is below v: h lower, or equal and u's id lower. */
HS_INLINE hs_uint hs_below(HS_GLOBAL const float* h, hs_int u, hs_int v) {
  const float hu = h[u], hv = h[v];
  return (hu < hv || (hu == hv && u < v)) ? 1u : 0u;
}

HS_INLINE hs_int hs_link_find(hs_int* parent, hs_int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/* Joins the components of slots x and y (the smaller root survives: counts do not depend on
 * it, but the result is the same on every device). */
HS_INLINE void hs_link_unite(hs_int* parent, hs_int x, hs_int y) {
  x = hs_link_find(parent, x);
  y = hs_link_find(parent, y);
  if (x < y) parent[y] = x;
  else if (y < x) parent[x] = y;
}

HS_INLINE hs_uint hs_saturate(hs_uint x, hs_uint max) { return x < max ? x : max; }

/* The common case first, without scratch: an interior vertex whose far facets have one colour
 * (an extremum), or whose mixed far facets (some neighbour below, some above) form one cycle
 * across the facets through v: then K- and K+ are discs and v is regular. The cycle is walked
 * from the first mixed far facet, across the facets that hold v and a two-coloured edge, until
 * it closes; it is the only one when its length is the number of mixed far facets. Returns the
 * code, or HS_LINK_OVERFLOW when the union-find must decide (a boundary vertex, a saddle). */
HS_INLINE hs_uint hs_vertex_link_quick(hs_int v, HS_GLOBAL const hs_uint* star_begin, HS_GLOBAL const hs_uint* star,
                                       HS_GLOBAL const hs_int4* tets, HS_GLOBAL const hs_uint* glue,
                                       HS_GLOBAL const float* h) {
  hs_uint mixed = 0, lower = 0, first = 0xFFFFFFFFu;
  const hs_uint begin = star_begin[v], end = star_begin[v + 1];
  for (hs_uint k = begin; k < end; ++k) {
    const hs_uint corner = star[k];
    const hs_uint t = corner >> 2, i = corner & 3u;
    const hs_int4 tv = tets[t];
    const hs_int w[4] = {tv.x, tv.y, tv.z, tv.w};
    hs_uint below = 0, boundary = 0;
    for (hs_uint j = 0; j < 4; ++j) {
      if (j == i) continue;
      below += hs_below(h, w[j], v);
      boundary |= glue[4 * t + j] == HS_GLUE_BOUNDARY ? 1u : 0u;
    }
    if (boundary) return HS_LINK_OVERFLOW;
    lower += below;
    if (below == 1 || below == 2) {
      if (mixed == 0) first = corner;
      ++mixed;
    }
  }
  if (begin == end) return HS_LINK_OVERFLOW;
  if (mixed == 0) return lower == 0 ? (1u << 8) : 1u; /* a minimum (K+ the sphere) or a maximum */
  /* The walk: (p, q) the two-coloured edge about to be crossed, r the fourth label. */
  hs_uint t = first >> 2, iv = first & 3u;
  hs_int4 tv = tets[t];
  hs_int w[4] = {tv.x, tv.y, tv.z, tv.w};
  hs_uint c[4] = {0, 0, 0, 0};
  for (hs_uint j = 0; j < 4; ++j) c[j] = j == iv ? 2u : hs_below(h, w[j], v);
  hs_uint p = 4, q = 4, r = 4;
  for (hs_uint j = 0; j < 4 && q == 4; ++j)
    for (hs_uint l = j + 1; l < 4; ++l)
      if (j != iv && l != iv && c[j] != c[l]) {
        p = j;
        q = l;
        break;
      }
  r = 6u - iv - p - q;
  hs_uint cp = c[p], cq = c[q];
  const hs_uint t0 = t;
  for (hs_uint steps = 1; steps <= mixed; ++steps) {
    const hs_uint g = glue[4 * t + r];
    if (g == HS_GLUE_BOUNDARY) return HS_LINK_OVERFLOW;
    const hs_uint next = (hs_uint)hs_glue_tet(g), perm = hs_glue_perm(g);
    if (next == t0) return steps == mixed ? (1u | (1u << 8)) : HS_LINK_OVERFLOW;
    const hs_uint np = hs_perm_image(perm, p), nq = hs_perm_image(perm, q), nr = hs_perm_image(perm, r);
    tv = tets[next];
    const hs_int nw[4] = {tv.x, tv.y, tv.z, tv.w};
    const hs_uint cw = hs_below(h, nw[nr], v);
    if (cw == cp) { /* cross (q, new) next, away from p */
      p = nq;
      q = nr;
      r = np;
      cp = cq;
      cq = cw;
    } else {        /* cross (p, new) next, away from q */
      p = np;
      q = nr;
      r = nq;
      cq = cw;
    }
    t = next;
  }
  return HS_LINK_OVERFLOW;
}

/* The link code of vertex v (see above). Reads star_begin[v..v+1], star (corners 4t + label of
 * the tetrahedra around v, from host/engine/resident.h's vertex star), tets, glue (boundary
 * facets) and h. ids, parent and flags are scratch of `capacity` entries. */
HS_INLINE hs_uint hs_vertex_link(hs_int v, HS_GLOBAL const hs_uint* star_begin, HS_GLOBAL const hs_uint* star,
                                 HS_GLOBAL const hs_int4* tets, HS_GLOBAL const hs_uint* glue,
                                 HS_GLOBAL const float* h, hs_int capacity, hs_int* ids, hs_int* parent,
                                 hs_uchar* flags) {
  const hs_uint quick = hs_vertex_link_quick(v, star_begin, star, tets, glue, h);
  if (quick != HS_LINK_OVERFLOW) return quick;
  hs_int n = 0;
  hs_uint m = 0, boundary = 0;
  const hs_uint end = star_begin[v + 1];
  for (hs_uint k = star_begin[v]; k < end; ++k) {
    const hs_uint corner = star[k];
    const hs_uint t = corner >> 2, i = corner & 3u;
    const hs_int4 tv = tets[t];
    const hs_int w[4] = {tv.x, tv.y, tv.z, tv.w};
    hs_int slot[4] = {-1, -1, -1, -1};
    for (hs_uint j = 0; j < 4; ++j) {
      if (j == i) continue;
      hs_int s = 0;
      while (s < n && ids[s] != w[j]) ++s;
      if (s == n) {
        if (n == capacity) return HS_LINK_OVERFLOW;
        ids[n] = w[j];
        parent[n] = n;
        flags[n] = (hs_uchar)hs_below(h, w[j], v);
        ++n;
      }
      slot[j] = s;
    }
    /* The far facet's three edges: ends on the same side are in one component. */
    {
      hs_uint p[3], q = 0;
      for (hs_uint j = 0; j < 4; ++j)
        if (j != i) p[q++] = j;
      for (hs_uint x = 0; x < 3; ++x) {
        const hs_int s0 = slot[p[x]], s1 = slot[p[(x + 1) % 3]];
        if ((flags[s0] & HS_LINK_LOWER) == (flags[s1] & HS_LINK_LOWER)) hs_link_unite(parent, s0, s1);
      }
    }
    /* A boundary facet through v (opposite label j != i) puts the link edge of the other two
     * labels on C. */
    for (hs_uint j = 0; j < 4; ++j) {
      if (j == i || glue[4 * t + j] != HS_GLUE_BOUNDARY) continue;
      hs_uint e[2], q = 0;
      for (hs_uint l = 0; l < 4; ++l)
        if (l != i && l != j) e[q++] = l;
      flags[slot[e[0]]] |= (hs_uchar)HS_LINK_ON_C;
      flags[slot[e[1]]] |= (hs_uchar)HS_LINK_ON_C;
      m += (flags[slot[e[0]]] & HS_LINK_LOWER) != (flags[slot[e[1]]] & HS_LINK_LOWER) ? 1u : 0u;
      boundary = 1;
    }
  }
  for (hs_int s = 0; s < n; ++s)
    if (flags[s] & HS_LINK_ON_C) {
      const hs_int r = hs_link_find(parent, s);
      flags[r] |= (hs_uchar)HS_LINK_TOUCHES_C;
    }
  hs_uint a = 0, b = 0, b_free = 0;
  for (hs_int s = 0; s < n; ++s) {
    if (hs_link_find(parent, s) != s) continue;
    if (flags[s] & HS_LINK_LOWER) {
      ++a;
    } else {
      ++b;
      b_free += (flags[s] & HS_LINK_TOUCHES_C) ? 0u : 1u;
    }
  }
  return hs_saturate(a, 255u) | (hs_saturate(b, 255u) << 8) | (hs_saturate(m, 255u) << 16) |
         (hs_saturate(b_free, 63u) << 24) | (boundary ? HS_LINK_BOUNDARY : 0u);
}

#endif
