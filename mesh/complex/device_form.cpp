#include "complex/device_form.h"

#include <stdexcept>

#include "common/ring.h"
#include "common/tnext.h"
#include "complex/ring_pass.h"

namespace hs {

std::vector<std::uint32_t> pack_gluings(const TetComplex& c) {
  if (c.num_tets() > HS_GLUE_MAX_TETS)
    throw std::length_error("more than 2^27 tetrahedra do not fit the packed gluing word");
  std::vector<std::uint32_t> glue(c.adj.size());
  for (std::size_t k = 0; k < glue.size(); ++k) glue[k] = hs_glue_pack(c.adj[k], c.pmt[k].code());
  return glue;
}

DeviceArrays device_arrays(const TetComplex& c, const std::vector<std::uint32_t>& glue) {
  DeviceArrays d;
  d.vertices = c.num_vertices();
  d.tets = c.num_tets();
  d.position = c.position.data();
  d.normal4 = c.normal4.empty() ? nullptr : c.normal4.data();
  d.param = c.param.empty() ? nullptr : c.param.data();
  d.tet_vertices = c.tet_vertices.data();
  d.glue = glue.data();
  d.owner_mask = c.owner_mask.empty() ? nullptr : c.owner_mask.data();
  return d;
}

namespace {

// The owners by one walk per ring in tetrahedron order, marking as it goes: what the ring pass
// does, on one thread and without its check that no walk comes back to a flag of its own (on a
// complex that passed only the structural check such a walk is possible, and it still ends).
std::vector<std::uint8_t> serial_owner_masks(std::int64_t T, const std::uint32_t* glue) {
  // The first (tetrahedron, local edge) of each ring in tetrahedron order owns it: every flag
  // of an earlier tetrahedron was marked by the walk of its own ring before.
  std::vector<std::uint8_t> owner(static_cast<std::size_t>(T), 0), seen(static_cast<std::size_t>(T), 0);
  for (std::int64_t t = 0; t < T; ++t) {
    for (hs_uint e = 0; e < 6; ++e) {
      if (seen[t] & (1u << e)) continue;
      owner[t] |= static_cast<std::uint8_t>(1u << e);
      hs_ring_walk w = hs_ring_begin(static_cast<hs_int>(t), e);
      std::uint64_t degree = 0;
      do {
        seen[w.tet] |= static_cast<std::uint8_t>(1u << hs_ring_edge(&w));
        if (++degree > 6 * static_cast<std::uint64_t>(T))
          throw std::logic_error("an edge ring longer than 6T: tnext is not a permutation of the flags");
      } while (hs_ring_step(&w, glue));
    }
  }
  return owner;
}

}  // namespace

std::vector<std::uint8_t> edge_owner_masks(std::int64_t T, const std::uint32_t* glue, unsigned threads) {
  std::vector<std::uint8_t> owner(static_cast<std::size_t>(T), 0);
  const bool ok = for_each_ring(T, glue, threads, [&](unsigned, const Ring& r) {
    owner[r.flags[0].tet] |= ring_pass::edge_bit(r.flags[0]);
    return true;
  });
  return ok ? owner : serial_owner_masks(T, glue);
}

}  // namespace hs
