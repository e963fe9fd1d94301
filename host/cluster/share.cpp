#include "cluster/share.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "common/ring.h"
#include "common/slice.h"
#include "common/tables.h"
#include "engine/resident.h"

namespace hs {

namespace {

class ArrayRows final : public ComplexRows {
 public:
  ArrayRows(const DeviceArrays& d, bool exact) : d_(d), exact_(exact) {
    for (std::int64_t k = 0; k < 4 * d.tets && !non_orientable_; ++k) non_orientable_ = hs_glue_is_even(d.glue[k]) != 0;
  }
  std::int64_t num_tets() const override { return d_.tets; }
  void tet(std::int64_t t, std::int32_t vertices[4], std::uint32_t glue[4]) const override {
    for (int i = 0; i < 4; ++i) vertices[i] = d_.tet_vertices[4 * t + i], glue[i] = d_.glue[4 * t + i];
  }
  void vertex(std::int64_t v, glm::vec4& position, glm::vec4& normal4) const override {
    position = d_.position[v];
    normal4 = d_.normal4 ? d_.normal4[v] : glm::vec4(0.0f);
  }
  bool exact_normals() const override { return exact_; }
  bool non_orientable() const override { return non_orientable_; }

 private:
  DeviceArrays d_;
  bool exact_;
  bool non_orientable_ = false;
};

struct Row {
  std::int32_t vertex[4];
  std::uint32_t glue[4];
};

// The rows read so far, by global tetrahedron.
class RowCache {
 public:
  explicit RowCache(const ComplexRows& rows) : rows_(rows) {}
  const Row& operator()(std::int64_t t) {
    auto it = held_.find(t);
    if (it == held_.end()) {
      Row r;
      rows_.tet(t, r.vertex, r.glue);
      it = held_.emplace(t, r).first;
    }
    return it->second;
  }
  const std::unordered_map<std::int64_t, Row>& held() const { return held_; }

 private:
  const ComplexRows& rows_;
  std::unordered_map<std::int64_t, Row> held_;
};

// visit(tetrahedron, labels) for each flag of the ring round local edge e of t (ring.h's walk,
// on rows read one at a time).
template <class Visit>
void walk_ring(RowCache& row, std::int64_t t, unsigned e, std::int64_t bound, Visit&& visit) {
  const std::uint32_t l0 = HS_EDGE_TUPLE_INDEX[e];
  std::int64_t tet = t;
  std::uint32_t labels = l0;
  bool open = false;
  std::int64_t steps = 0;
  visit(tet, labels);
  for (;;) {
    const std::uint32_t word = row(tet).glue[HS_LABELS_FACET[labels]];
    if (word == HS_GLUE_BOUNDARY) {
      open = true;
      break;
    }
    const std::int64_t next = word >> 5;
    const std::uint32_t next_labels = HS_TNEXT_BY_INDEX[labels][word & 31u];
    if (next == t && next_labels == l0) break;
    if (++steps > bound) throw std::logic_error("a ring longer than 6T: the rows fail the structural check");
    tet = next;
    labels = next_labels;
    visit(tet, labels);
  }
  if (!open) return;
  tet = t;
  labels = l0 ^ 1u;
  for (;;) {
    const std::uint32_t word = row(tet).glue[HS_LABELS_FACET[labels]];
    if (word == HS_GLUE_BOUNDARY) return;
    if (++steps > bound) throw std::logic_error("a ring longer than 6T: the rows fail the structural check");
    labels = HS_TNEXT_BY_INDEX[labels][word & 31u];
    tet = word >> 5;
    visit(tet, labels);
  }
}

std::uint8_t edge_bit_of(std::uint32_t labels) { return static_cast<std::uint8_t>(1u << HS_LABELS_EDGE[labels]); }

}  // namespace

std::unique_ptr<ComplexRows> rows_of(const DeviceArrays& d, bool exact_normals) {
  return std::make_unique<ArrayRows>(d, exact_normals);
}

RankShare make_share(const ComplexRows& rows, const Deal& deal, int rank) {
  if (rank < 0 || rank >= deal.ranks) throw std::invalid_argument("rank " + std::to_string(rank) + " of " + std::to_string(deal.ranks));
  RankShare s;
  s.rank = rank;
  s.deal = deal;
  s.non_orientable = rows.non_orientable();
  RowCache row(rows);
  // Every ring round an edge of an own tetrahedron, walked once (its flags marked), gives the
  // ghost layer.
  std::unordered_map<std::int64_t, std::uint8_t> seen;
  const std::int64_t bound = 6 * rows.num_tets();
  for (const auto& [lo, hi] : deal.ranges(rank))
    for (std::int64_t t = lo; t < hi; ++t)
      for (unsigned e = 0; e < 6; ++e) {
        if (seen[t] & (1u << e)) continue;
        walk_ring(row, t, e, bound, [&](std::int64_t u, std::uint32_t labels) { seen[u] |= edge_bit_of(labels); });
      }
  s.global_tet.reserve(row.held().size());
  for (const auto& [t, r] : row.held()) s.global_tet.push_back(t);
  std::sort(s.global_tet.begin(), s.global_tet.end());
  std::unordered_map<std::int64_t, std::int32_t> local_tet;
  local_tet.reserve(s.global_tet.size());
  for (std::size_t k = 0; k < s.global_tet.size(); ++k) local_tet.emplace(s.global_tet[k], static_cast<std::int32_t>(k));
  for (const std::int64_t t : s.global_tet) {
    const Row& r = row(t);
    for (const std::int32_t v : r.vertex) s.global_vertex.push_back(v);
  }
  std::sort(s.global_vertex.begin(), s.global_vertex.end());
  s.global_vertex.erase(std::unique(s.global_vertex.begin(), s.global_vertex.end()), s.global_vertex.end());
  TetComplex& c = s.complex;
  c.position.resize(s.global_vertex.size());
  c.normal4.resize(s.global_vertex.size());
  for (std::size_t v = 0; v < s.global_vertex.size(); ++v) rows.vertex(s.global_vertex[v], c.position[v], c.normal4[v]);
  c.exact_normals = rows.exact_normals();
  const std::size_t T = s.global_tet.size();
  c.tet_vertices.resize(4 * T);
  c.adj.assign(4 * T, -1);
  c.pmt.assign(4 * T, Perm());
  for (std::size_t k = 0; k < T; ++k) {
    const Row& r = row(s.global_tet[k]);
    s.own += deal.rank_of(s.global_tet[k]) == rank;
    for (int i = 0; i < 4; ++i) {
      c.tet_vertices[4 * k + i] = static_cast<std::int32_t>(
          std::lower_bound(s.global_vertex.begin(), s.global_vertex.end(), r.vertex[i]) - s.global_vertex.begin());
      if (r.glue[i] == HS_GLUE_BOUNDARY) continue;
      const auto it = local_tet.find(r.glue[i] >> 5);
      if (it == local_tet.end()) continue;  // a tetrahedron of the whole complex this share does not hold
      c.adj[4 * k + i] = it->second;
      c.pmt[4 * k + i] = Perm::from_index(r.glue[i] & 31u);
    }
  }
  c.provenance = "rank " + std::to_string(rank) + " of " + std::to_string(deal.ranks);
  return s;
}

std::unique_ptr<Engine> make_share_engine(const RankShare& share, const EngineOptions& options) {
  ResidentComplex r = make_resident(share.complex, HS_SCAN_BLOCK);
  r.non_orientable = share.non_orientable;
  return make_engine(std::make_shared<const ResidentComplex>(std::move(r)), options);
}

SectionPiece own_piece(const RankShare& share, const Surface& s, const Hyperplane& h) {
  const TetComplex& c = share.complex;
  SectionPiece p;
  // Each surface vertex's edge: the (tetrahedron, local edge) of a triangle corner on it, as
  // hs_triangles (kernels/common/slice.h) reads them; its key is the edge's owner in the whole
  // complex, the first tetrahedron of its ring (every ring round an edge of an own tetrahedron
  // is whole in the share, and the share keeps the whole complex's order).
  const std::uint32_t flip = h.left_handed ? 1u : 0u, one = 1u + flip, two = 2u - flip;
  std::vector<std::int64_t> piece_of(s.num_vertices(), -1);
  std::vector<std::uint32_t> glue(c.adj.size());
  for (std::size_t k = 0; k < glue.size(); ++k) glue[k] = hs_glue_pack(c.adj[k], c.pmt[k].code());
  auto key_of = [&](std::int64_t t, std::uint32_t e) {
    hs_ring_walk w = hs_ring_begin(static_cast<hs_int>(t), e);
    std::int64_t first = t;
    std::uint32_t first_edge = e;
    do {
      if (w.tet < first) first = w.tet, first_edge = hs_ring_edge(&w);
    } while (hs_ring_step(&w, glue.data()));
    return (static_cast<std::uint64_t>(share.global_tet[first]) << 3) | first_edge;
  };
  for (std::size_t tri = 0; tri < s.num_triangles(); ++tri) {
    const std::int64_t t = s.triangle_tet[tri];
    if (!share.owns(t)) continue;
    const std::int32_t* v = &c.tet_vertices[4 * t];
    const hs_uint code = hs_case_of(hs_int4(v[0], v[1], v[2], v[3]), c.position.data(), h.normal, h.offset);
    const std::uint32_t word = HS_CASE_TRIANGLE_WORD[code];
    // A tetrahedron's second triangle follows its first.
    const bool second = tri > 0 && s.triangle_tet[tri - 1] == t;
    const std::uint32_t base = second ? 3u : 0u, corner_slot[3] = {base, base + one, base + two};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t id = s.triangles[3 * tri + k];
      if (piece_of[id] < 0) {
        piece_of[id] = static_cast<std::int64_t>(p.key.size());
        p.key.push_back(key_of(t, hs_word_edge(word, corner_slot[k])));
        p.position.push_back(s.position[id]);
        p.normal.push_back(s.normal[id]);
        p.rgba.push_back(s.rgba[id]);
      }
      p.triangles.push_back(static_cast<std::uint32_t>(piece_of[id]));
    }
    p.triangle_tet.push_back(share.global_tet[t]);
  }
  for (const std::int32_t t : s.active_tets)
    if (share.owns(t)) p.active_tets.push_back(share.global_tet[t]);
  return p;
}

Surface merge_pieces(const std::vector<SectionPiece>& pieces) {
  // Vertices by key, one per key.
  struct At {
    std::uint64_t key;
    std::size_t piece, vertex;
  };
  std::vector<At> all;
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (std::size_t v = 0; v < pieces[p].key.size(); ++v) all.push_back({pieces[p].key[v], p, v});
  std::sort(all.begin(), all.end(), [](const At& a, const At& b) {
    return a.key != b.key ? a.key < b.key : a.piece < b.piece;
  });
  Surface out;
  std::vector<std::vector<std::uint32_t>> id(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p) id[p].resize(pieces[p].key.size());
  for (std::size_t k = 0; k < all.size(); ++k) {
    const SectionPiece& from = pieces[all[k].piece];
    const std::size_t v = all[k].vertex;
    if (k == 0 || all[k].key != all[k - 1].key) {
      out.position.push_back(from.position[v]);
      out.normal.push_back(from.normal[v]);
      out.rgba.push_back(from.rgba[v]);
    } else {
      const std::size_t u = out.position.size() - 1;
      if (out.position[u] != from.position[v] || out.normal[u] != from.normal[v] || out.rgba[u] != from.rgba[v])
        throw std::logic_error("two ranks computed the surface vertex of edge key " + std::to_string(all[k].key) +
                               " differently");
    }
    id[all[k].piece][v] = static_cast<std::uint32_t>(out.position.size() - 1);
  }
  // Triangles by their tetrahedron (no tetrahedron is two ranks' own), in each its order.
  struct Tri {
    std::int64_t tet;
    std::size_t piece, index;
  };
  std::vector<Tri> tris;
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (std::size_t t = 0; t < pieces[p].triangle_tet.size(); ++t) tris.push_back({pieces[p].triangle_tet[t], p, t});
  std::stable_sort(tris.begin(), tris.end(), [](const Tri& a, const Tri& b) { return a.tet < b.tet; });
  for (const Tri& t : tris) {
    for (int k = 0; k < 3; ++k) out.triangles.push_back(id[t.piece][pieces[t.piece].triangles[3 * t.index + k]]);
    out.triangle_tet.push_back(static_cast<std::int32_t>(t.tet));
  }
  for (const SectionPiece& p : pieces) out.active_tets.insert(out.active_tets.end(), p.active_tets.begin(), p.active_tets.end());
  std::sort(out.active_tets.begin(), out.active_tets.end());
  return out;
}

}  // namespace hs
