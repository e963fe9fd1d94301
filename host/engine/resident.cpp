#include "engine/resident.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/common.hpp>

#include "common/tnext.h"
#include "common/ring.h"
#include "common/slice.h"
#include "complex/validate.h"
#include "files/threads.h"

namespace hs {

VertexStar make_vertex_star(const ResidentArray<hs_int4>& tets, hs_uint num_vertices) {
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

namespace {

// The resident complex's culling boxes, from its device-form arrays (guard passed), on every
// hardware thread. Positions are finite (the guard checked), so plain comparisons are min and
// max (glm's call fminf and fmaxf for NaN's sake: a tenth of a slice command's time at 800k).
void finish_resident(ResidentComplex& r, hs_uint block) {
  if (block == 0 || block % HS_SUB_BLOCK != 0)
    throw std::invalid_argument("culling blocks must be a multiple of " + std::to_string(HS_SUB_BLOCK) + " tetrahedra");
  const std::int64_t T = r.num_tets();
  // Boxes of the culling blocks (on the host) and of their sub-blocks (classification): each
  // sub-block's from its tetrahedra, each block's from its sub-blocks (block is a multiple of
  // HS_SUB_BLOCK).
  const std::int64_t nsub = (T + HS_SUB_BLOCK - 1) / HS_SUB_BLOCK;
  std::vector<hs_float4> sub_box(2 * static_cast<std::size_t>(nsub));
  const unsigned threads = hardware_threads();
  auto work = [&](unsigned k) {
    for (std::int64_t b = k; b < nsub; b += threads) {
      glm::vec4 lo(INFINITY), hi(-INFINITY);
      for (std::int64_t t = b * HS_SUB_BLOCK; t < std::min<std::int64_t>(T, (b + 1) * HS_SUB_BLOCK); ++t)
        for (int i = 0; i < 4; ++i) {
          const glm::vec4& x = r.position[r.tets[t][i]];
          for (int a = 0; a < 4; ++a) {
            lo[a] = x[a] < lo[a] ? x[a] : lo[a];
            hi[a] = x[a] > hi[a] ? x[a] : hi[a];
          }
        }
      sub_box[2 * b] = lo;
      sub_box[2 * b + 1] = hi;
    }
  };
  on_threads(threads, work);
  const std::int64_t per = block / HS_SUB_BLOCK, n = (T + block - 1) / block;
  r.block_box.resize(2 * n);
  for (std::int64_t b = 0; b < n; ++b) {
    glm::vec4 lo(INFINITY), hi(-INFINITY);
    for (std::int64_t k = b * per; k < std::min(nsub, (b + 1) * per); ++k) {
      lo = glm::min(lo, sub_box[2 * k]);
      hi = glm::max(hi, sub_box[2 * k + 1]);
    }
    r.block_box[2 * b] = lo;
    r.block_box[2 * b + 1] = hi;
  }
  r.sub_box = ResidentArray<hs_float4>(std::move(sub_box));
}

// The engine's guard on the device form; whether some gluing is even.
void guard(ResidentComplex& r) {
  DeviceArrays d;
  d.vertices = r.num_vertices();
  d.tets = r.num_tets();
  d.position = r.position.data();
  d.normal4 = r.vertex_normal4.data();
  d.tet_vertices = reinterpret_cast<const std::int32_t*>(r.tets.data());
  d.glue = r.glue.data();
  const Validation v = check_device_structure(d);
  if (!v.ok) throw std::invalid_argument("the engine refuses this complex: " + v.error);
  r.non_orientable = !v.topology.oriented;
}

}  // namespace

ResidentComplex make_resident(const TetComplex& c, hs_uint block) {
  // The engine's own guard, whoever calls it: on a complex that passes it every walk stays on
  // tetrahedra that hold its edge, so the kernels stay within their arrays.
  const Validation v = check_structure(c);
  if (!v.ok) throw std::invalid_argument("the engine refuses this complex: " + v.error);
  if (c.normal4.size() != c.position.size()) throw std::invalid_argument("the complex has no vertex 4-normals");
  ResidentComplex r;
  r.position = ResidentArray<hs_float4>(std::vector<hs_float4>(c.position.begin(), c.position.end()));
  r.vertex_normal4 = ResidentArray<hs_float4>(std::vector<hs_float4>(c.normal4.begin(), c.normal4.end()));
  const std::int64_t T = c.num_tets();
  std::vector<hs_int4> tets(T);
  for (std::int64_t t = 0; t < T; ++t) tets[t] = hs_int4(c.vertex(t, 0), c.vertex(t, 1), c.vertex(t, 2), c.vertex(t, 3));
  r.tets = ResidentArray<hs_int4>(std::move(tets));
  std::vector<hs_uint> glue = pack_gluings(c);
  // Found here from the rings, whatever the complex says (its masks may predate a change).
  r.owner_mask = ResidentArray<hs_uchar>(edge_owner_masks(T, glue.data()));
  // check_structure above was the guard (on the same arrays, packed faithfully once they pass).
  r.non_orientable = std::any_of(glue.begin(), glue.end(), [](hs_uint g) { return hs_glue_is_even(g) != 0; });
  r.glue = ResidentArray<hs_uint>(std::move(glue));
  r.exact_normals = c.exact_normals;
  finish_resident(r, block);
  return r;
}

ResidentComplex make_resident(const ComplexFile& f, hs_uint block) {
  if (!f.normal4()) throw std::invalid_argument("the complex has no vertex 4-normals");
  const std::shared_ptr<const void> keep = f.bytes();
  const std::size_t V = static_cast<std::size_t>(f.num_vertices()), T = static_cast<std::size_t>(f.num_tets());
  ResidentComplex r;
  r.position = ResidentArray<hs_float4>(f.position(), V, keep);
  r.vertex_normal4 = ResidentArray<hs_float4>(f.normal4(), V, keep);
  r.tets = ResidentArray<hs_int4>(reinterpret_cast<const hs_int4*>(f.tets()), T, keep);
  r.glue = ResidentArray<hs_uint>(f.glue(), 4 * T, keep);
  r.owner_mask = ResidentArray<hs_uchar>(f.owner(), T, keep);
  r.exact_normals = f.exact_normals();
  guard(r);
  finish_resident(r, block);
  return r;
}

ResidentComplex make_resident(DeviceForm&& d, hs_uint block) {
  if (d.vertex_normal4.size() != d.position.size()) throw std::invalid_argument("the complex has no vertex 4-normals");
  if (d.glue.size() != 4 * d.tets.size()) throw std::invalid_argument("gluing words of another complex");
  ResidentComplex r;
  r.position = ResidentArray<hs_float4>(std::move(d.position));
  r.vertex_normal4 = ResidentArray<hs_float4>(std::move(d.vertex_normal4));
  r.tets = ResidentArray<hs_int4>(std::move(d.tets));
  r.glue = ResidentArray<hs_uint>(std::move(d.glue));
  r.exact_normals = d.exact_normals;
  guard(r);
  r.owner_mask = ResidentArray<hs_uchar>(edge_owner_masks(r.num_tets(), r.glue.data()));
  finish_resident(r, block);
  return r;
}

double device_bytes_per_tet(const TetComplex& c) { return device_bytes_per_tet(c.num_vertices(), c.num_tets()); }

double device_bytes_per_tet(std::int64_t vertices, std::int64_t tets) {
  if (tets == 0) return 0.0;
  const double per_tet = 4 * sizeof(std::int32_t) + 4 * sizeof(std::uint32_t) + sizeof(std::uint8_t) +
                         2.0 * sizeof(glm::vec4) / HS_SUB_BLOCK;
  const double per_vertex = 2 * sizeof(glm::vec4);
  return per_tet + per_vertex * double(vertices) / double(tets);
}

}  // namespace hs

namespace hs {

double slice_working_bytes(std::int64_t vertices, std::int64_t tets) {
  return 6.0 * double(tets) + 8.0 * double(vertices);
}

}  // namespace hs
