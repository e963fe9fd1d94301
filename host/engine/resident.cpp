#include "engine/resident.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/common.hpp>

#include "common/tnext.h"
#include "common/ring.h"
#include "common/slice.h"
#include "complex/validate.h"

namespace hs {

VertexStar make_vertex_star(const std::vector<hs_int4>& tets, hs_uint num_vertices) {
  VertexStar star;
  star.begin.assign(static_cast<std::size_t>(num_vertices) + 1, 0);
  for (const hs_int4& t : tets)
    for (int i = 0; i < 4; ++i) ++star.begin[static_cast<std::size_t>(t[i]) + 1];
  hs_uint largest = 0;
  for (hs_uint v = 0; v < num_vertices; ++v) {
    largest = std::max(largest, star.begin[v + 1]);
    star.begin[v + 1] += star.begin[v];
  }
  // A link with F triangles has at most F + 2 vertices (a disc: V = 1 + (F + boundary
  // edges) / 2 with at most V boundary edges; a sphere F / 2 + 2).
  star.max_link = largest + 2;
  star.corner.resize(4 * tets.size());
  std::vector<hs_uint> next(star.begin.begin(), star.begin.end() - 1);
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int i = 0; i < 4; ++i) star.corner[next[tets[t][i]]++] = static_cast<hs_uint>(4 * t + i);
  return star;
}

ResidentComplex make_resident(const TetComplex& c, hs_uint block) {
  // The engine's own guard, whoever calls it: on a complex that passes it every walk stays on
  // tetrahedra that hold its edge, so the kernels stay within their arrays.
  const Validation v = check_structure(c);
  if (!v.ok) throw std::invalid_argument("the engine refuses this complex: " + v.error);
  if (c.normal4.size() != c.position.size())
    throw std::invalid_argument("the complex has no vertex 4-normals");
  ResidentComplex r;
  r.position.assign(c.position.begin(), c.position.end());
  r.vertex_normal4.assign(c.normal4.begin(), c.normal4.end());
  const std::int64_t T = c.num_tets();
  r.tets.resize(T);
  for (std::int64_t t = 0; t < T; ++t)
    r.tets[t] = hs_int4(c.vertex(t, 0), c.vertex(t, 1), c.vertex(t, 2), c.vertex(t, 3));
  r.glue = pack_gluings(c);
  for (const hs_uint g : r.glue) r.non_orientable = r.non_orientable || hs_glue_is_even(g);
  r.owner_mask.assign(T, 0);
  // Owners: the first (tetrahedron, local edge) of each ring in tetrahedron order. The walk
  // is tnext's orbit, a cycle since tnext permutes the flags of a complex that passed
  // check_structure; its length is the edge's degree. Its members, in walk order from the
  // owner, are the ring's routing addresses.
  std::vector<hs_uchar> seen(T, 0);
  r.edge_base.resize(T);
  r.ring_member.reserve(6 * static_cast<std::size_t>(T));
  r.ring_begin.push_back(0);
  for (std::int64_t t = 0; t < T; ++t) {
    r.edge_base[t] = static_cast<hs_uint>(r.ring_begin.size() - 1);
    for (hs_uint e = 0; e < 6; ++e) {
      if (seen[t] & (1u << e)) continue;
      r.owner_mask[t] |= static_cast<hs_uchar>(1u << e);
      hs_ring_walk w = hs_ring_begin(static_cast<hs_int>(t), e);
      hs_uint degree = 0;
      do {
        const hs_uint edge = hs_ring_edge(&w);
        seen[w.tet] |= static_cast<hs_uchar>(1u << edge);
        r.ring_member.push_back(hs_ring_member(static_cast<hs_uint>(w.tet), edge, w.sign < 0.0f ? 1u : 0u));
        if (++degree > 6 * static_cast<std::uint64_t>(T))
          throw std::logic_error("an edge ring longer than 6T: tnext is not a permutation of the flags");
      } while (hs_ring_step(&w, r.glue.data()));
      r.ring_member.back() |= HS_RING_LAST;
      r.ring_begin.push_back(static_cast<hs_uint>(r.ring_member.size()));
    }
  }
  // Spare members for the router's prefetch, which reads HS_RING_PAD members of every ring.
  r.ring_member.insert(r.ring_member.end(), HS_RING_PAD, HS_RING_LAST);
  // Boxes of the culling blocks (on the host) and of their sub-blocks (classification).
  auto boxes = [&](std::int64_t size, std::vector<hs_float4>& out) {
    const std::int64_t n = (T + size - 1) / size;
    out.resize(2 * n);
    for (std::int64_t b = 0; b < n; ++b) {
      glm::vec4 lo(INFINITY), hi(-INFINITY);
      for (std::int64_t t = b * size; t < std::min<std::int64_t>(T, (b + 1) * size); ++t)
        for (int i = 0; i < 4; ++i) {
          lo = glm::min(lo, c.position[c.vertex(t, i)]);
          hi = glm::max(hi, c.position[c.vertex(t, i)]);
        }
      out[2 * b] = lo;
      out[2 * b + 1] = hi;
    }
  };
  boxes(block, r.block_box);
  boxes(HS_SUB_BLOCK, r.sub_box);
  return r;
}

std::vector<std::uint32_t> pack_gluings(const TetComplex& c) {
  if (c.num_tets() > HS_GLUE_MAX_TETS)
    throw std::length_error("more than 2^27 tetrahedra do not fit the packed gluing word");
  std::vector<std::uint32_t> glue(c.adj.size());
  for (std::size_t k = 0; k < glue.size(); ++k) glue[k] = hs_glue_pack(c.adj[k], c.pmt[k].code());
  return glue;
}

double device_bytes_per_tet(const TetComplex& c) {
  if (c.num_tets() == 0) return 0.0;
  // Vertex ids, gluings, the edge base and six ring members per tetrahedron; the ring bounds
  // per edge are about one per tetrahedron (an edge has five or six tetrahedra around it in a
  // Delaunay mesh, a tetrahedron six edges), counted here as one.
  const double per_tet = 4 * sizeof(std::int32_t) + 4 * sizeof(std::uint32_t) + 8 * sizeof(std::uint32_t);
  const double per_vertex = 2 * sizeof(glm::vec4);
  return per_tet + per_vertex * double(c.num_vertices()) / double(c.num_tets());
}

}  // namespace hs
