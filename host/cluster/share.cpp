#include "cluster/share.h"

#include <algorithm>
#include <stdexcept>
#include <string>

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
  std::int64_t num_vertices() const override { return d_.vertices; }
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

// A bit per tetrahedron (or vertex) of the whole complex, and each set bit's rank among them:
// what a share holds, and its local ids, without a map.
class BitSet {
 public:
  explicit BitSet(std::int64_t n) : words_(static_cast<std::size_t>((n + 63) / 64), 0) {}
  void set(std::int64_t k) { words_[k >> 6] |= std::uint64_t(1) << (k & 63); }
  bool test(std::int64_t k) const { return (words_[k >> 6] >> (k & 63)) & 1u; }
  // After the last set: the prefix counts for rank().
  void index() {
    before_.resize(words_.size());
    std::uint32_t n = 0;
    for (std::size_t w = 0; w < words_.size(); ++w) before_[w] = n, n += static_cast<std::uint32_t>(__builtin_popcountll(words_[w]));
    count_ = n;
  }
  std::int32_t rank(std::int64_t k) const {
    const std::uint64_t below = words_[k >> 6] & ((std::uint64_t(1) << (k & 63)) - 1);
    return static_cast<std::int32_t>(before_[k >> 6] + static_cast<std::uint32_t>(__builtin_popcountll(below)));
  }
  std::int64_t count() const { return count_; }
  std::vector<std::int64_t> members() const {
    std::vector<std::int64_t> out;
    out.reserve(static_cast<std::size_t>(count_));
    for (std::size_t w = 0; w < words_.size(); ++w)
      for (std::uint64_t x = words_[w]; x; x &= x - 1) out.push_back(std::int64_t(w) * 64 + __builtin_ctzll(x));
    return out;
  }

 private:
  std::vector<std::uint64_t> words_;
  std::vector<std::uint32_t> before_;
  std::int64_t count_ = 0;
};

// The gluing word of facet f of t, read from the rows.
std::uint32_t glue_of(const ComplexRows& rows, std::int64_t t, unsigned f) {
  std::int32_t v[4];
  std::uint32_t g[4];
  rows.tet(t, v, g);
  return g[f];
}

// visit(tetrahedron, labels) for each flag of the ring round local edge e of t (ring.h's walk,
// on rows read one at a time). A walker of its own: the ring pass's (complex/ring_pass.h) reads
// the gluing array directly, and made to read through an accessor it ran the validation at 1.27
// s instead of 0.74 (alternating runs at 800k).
template <class Visit>
void walk_ring(const ComplexRows& rows, std::int64_t t, unsigned e, std::int64_t bound, Visit&& visit) {
  const std::uint32_t l0 = HS_EDGE_TUPLE_INDEX[e];
  std::int64_t tet = t;
  std::uint32_t labels = l0;
  bool open = false;
  std::int64_t steps = 0;
  visit(tet, labels);
  for (;;) {
    const std::uint32_t word = glue_of(rows, tet, HS_LABELS_FACET[labels]);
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
    const std::uint32_t word = glue_of(rows, tet, HS_LABELS_FACET[labels]);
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

RankShare make_share(const ComplexRows& rows, const Deal& deal, int rank, ShareHalo halo) {
  if (rank < 0 || rank >= deal.ranks) throw std::invalid_argument("rank " + std::to_string(rank) + " of " + std::to_string(deal.ranks));
  RankShare s;
  s.rank = rank;
  s.deal = deal;
  s.non_orientable = rows.non_orientable();
  const std::int64_t T = rows.num_tets(), V = rows.num_vertices();
  // The own tetrahedra's flags walked (a ring once), by their index among the own ones.
  const std::int64_t period = std::int64_t(deal.ranks) * deal.chunk;
  auto own_index = [&](std::int64_t t) { return (t / period) * deal.chunk + t % deal.chunk; };
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(deal.tets_of(rank)), 0);
  BitSet held(T);
  const std::int64_t bound = 6 * T;
  for (const auto& [lo, hi] : deal.ranges(rank))
    for (std::int64_t t = lo; t < hi; ++t) {
      held.set(t);
      for (unsigned e = 0; e < 6; ++e) {
        if (seen[own_index(t)] & (1u << e)) continue;
        walk_ring(rows, t, e, bound, [&](std::int64_t u, std::uint32_t labels) {
          held.set(u);
          if (deal.rank_of(u) == rank) seen[own_index(u)] |= edge_bit_of(labels);
        });
      }
    }
  std::vector<std::uint8_t>().swap(seen);
  if (halo == ShareHalo::VertexStars) {
    // Each vertex of an own tetrahedron once: its star, from the tetrahedron across the facets
    // that hold the vertex (those other than the one opposite it).
    BitSet starred(V);
    std::vector<std::int64_t> stack, star;
    for (const auto& [lo, hi] : deal.ranges(rank))
      for (std::int64_t t = lo; t < hi; ++t) {
        std::int32_t tv[4];
        std::uint32_t tg[4];
        rows.tet(t, tv, tg);
        for (const std::int32_t x : tv) {
          if (starred.test(x)) continue;
          starred.set(x);
          stack.assign(1, t);
          star.assign(1, t);
          while (!stack.empty()) {
            const std::int64_t u = stack.back();
            stack.pop_back();
            held.set(u);
            std::int32_t v[4];
            std::uint32_t g[4];
            rows.tet(u, v, g);
            for (int f = 0; f < 4; ++f) {
              if (v[f] == x || g[f] == HS_GLUE_BOUNDARY) continue;
              const std::int64_t next = g[f] >> 5;
              if (std::find(star.begin(), star.end(), next) != star.end()) continue;
              if (static_cast<std::int64_t>(star.size()) > bound) throw std::logic_error("a vertex star larger than the complex");
              star.push_back(next);
              stack.push_back(next);
            }
          }
        }
      }
  }
  held.index();
  s.global_tet = held.members();
  BitSet vertices(V);
  for (const std::int64_t t : s.global_tet) {
    std::int32_t v[4];
    std::uint32_t g[4];
    rows.tet(t, v, g);
    for (const std::int32_t x : v) vertices.set(x);
  }
  vertices.index();
  s.global_vertex = vertices.members();
  DeviceForm d;
  d.position.resize(s.global_vertex.size());
  d.vertex_normal4.resize(s.global_vertex.size());
  for (std::size_t v = 0; v < s.global_vertex.size(); ++v) rows.vertex(s.global_vertex[v], d.position[v], d.vertex_normal4[v]);
  d.exact_normals = rows.exact_normals();
  d.tets.resize(s.global_tet.size());
  d.glue.resize(4 * s.global_tet.size());
  for (std::size_t k = 0; k < s.global_tet.size(); ++k) {
    std::int32_t v[4];
    std::uint32_t g[4];
    rows.tet(s.global_tet[k], v, g);
    s.own += deal.rank_of(s.global_tet[k]) == rank;
    d.tets[k] = hs_int4(vertices.rank(v[0]), vertices.rank(v[1]), vertices.rank(v[2]), vertices.rank(v[3]));
    for (int i = 0; i < 4; ++i) {
      const bool kept = g[i] != HS_GLUE_BOUNDARY && held.test(g[i] >> 5);
      // A tetrahedron of the whole complex that this share does not hold: a boundary facet.
      d.glue[4 * k + i] = kept ? (static_cast<std::uint32_t>(held.rank(g[i] >> 5)) << 5) | (g[i] & 31u) : HS_GLUE_BOUNDARY;
    }
  }
  if (s.global_tet.empty()) return s;
  ResidentComplex r = make_resident(std::move(d), HS_SCAN_BLOCK);
  r.non_orientable = s.non_orientable;
  s.resident = std::make_shared<const ResidentComplex>(std::move(r));
  return s;
}

std::vector<std::int32_t> reported_vertices(const RankShare& share) {
  std::vector<std::int32_t> out;
  if (!share.resident) return out;
  const hs_int4* tets = share.resident->tets.data();
  // The share keeps the whole complex's order: a vertex's first local tetrahedron is the lowest
  // of its star where the share holds the star whole.
  std::vector<std::int64_t> first(share.global_vertex.size(), -1);
  for (std::int64_t t = 0; t < share.num_tets(); ++t) {
    const hs_int4 v = tets[t];
    for (const std::int32_t x : {v.x, v.y, v.z, v.w})
      if (first[static_cast<std::size_t>(x)] < 0) first[static_cast<std::size_t>(x)] = t;
  }
  for (std::size_t x = 0; x < first.size(); ++x)
    if (first[x] >= 0 && share.owns(first[x])) out.push_back(static_cast<std::int32_t>(x));
  return out;
}

std::unique_ptr<Engine> make_share_engine(const RankShare& share, const EngineOptions& options) {
  if (!share.resident) throw std::invalid_argument("rank " + std::to_string(share.rank) + " holds no tetrahedra");
  EngineOptions o = options;
  o.vertex_owners = true;  // own_piece keys the vertices by them
  return make_engine(share.resident, o);
}

SectionPiece own_piece(const RankShare& share, const Surface& s) {
  SectionPiece p;
  if (!share.resident) return p;
  if (s.vertex_owner.size() != s.num_vertices())
    throw std::logic_error("own_piece: the section has no vertex owners (EngineOptions::vertex_owners)");
  // The own triangles, and the vertices they use.
  const std::size_t nt = s.num_triangles(), nv = s.num_vertices();
  std::vector<std::uint8_t> own(nt), used(nv, 0);
  std::size_t own_triangles = 0;
  for (std::size_t tri = 0; tri < nt; ++tri) {
    own[tri] = share.owns(s.triangle_tet[tri]) ? 1 : 0;
    if (!own[tri]) continue;
    ++own_triangles;
    for (int k = 0; k < 3; ++k) used[s.triangles[3 * tri + k]] = 1;
  }
  // Each one's key is its edge's owner in the whole complex: the router's owner in the share,
  // the first tetrahedron of the edge's ring (every ring round an edge of an own tetrahedron is
  // whole in the share, and the share keeps the whole complex's order), by its global id. The
  // engine numbers the vertices in their owners' order, so the keys come sorted and the pieces
  // merge in one pass.
  const std::size_t own_vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  p.key.reserve(own_vertices);
  p.position.reserve(own_vertices);
  p.normal.reserve(own_vertices);
  p.rgba.reserve(own_vertices);
  std::vector<std::uint32_t> piece_of(nv, 0);
  for (std::size_t id = 0; id < nv; ++id) {
    if (!used[id]) continue;
    const std::uint32_t owner = s.vertex_owner[id];
    const std::int64_t t = s.active_tets[owner >> 3];
    piece_of[id] = static_cast<std::uint32_t>(p.key.size());
    p.key.push_back((static_cast<std::uint64_t>(share.global_tet[t]) << 3) | (owner & 7u));
    p.position.push_back(s.position[id]);
    p.normal.push_back(s.normal[id]);
    p.rgba.push_back(s.rgba[id]);
  }
  p.triangles.reserve(3 * own_triangles);
  p.triangle_tet.reserve(own_triangles);
  for (std::size_t tri = 0; tri < nt; ++tri) {
    if (!own[tri]) continue;
    for (int k = 0; k < 3; ++k) p.triangles.push_back(piece_of[s.triangles[3 * tri + k]]);
    p.triangle_tet.push_back(share.global_tet[s.triangle_tet[tri]]);
  }
  for (const std::int32_t t : s.active_tets)
    if (share.owns(t)) p.active_tets.push_back(share.global_tet[t]);
  return p;
}

Surface merge_pieces(const std::vector<SectionPiece>& pieces) {
  // Each piece's vertices are in key order and its triangles in tetrahedron order (own_piece):
  // one pass over the heads of the pieces merges them.
  Surface out;
  const std::size_t n = pieces.size();
  std::vector<std::vector<std::uint32_t>> id(n);
  std::size_t keys = 0, triangles = 0, cut = 0;
  for (std::size_t p = 0; p < n; ++p) {
    id[p].resize(pieces[p].key.size());
    keys += pieces[p].key.size();
    triangles += pieces[p].triangle_tet.size();
    cut += pieces[p].active_tets.size();
  }
  out.position.reserve(keys);  // at most: shared vertices come once
  out.normal.reserve(keys);
  out.rgba.reserve(keys);
  out.triangles.reserve(3 * triangles);
  out.triangle_tet.reserve(triangles);
  out.active_tets.reserve(cut);
  std::vector<std::size_t> at(n, 0);
  for (;;) {
    std::size_t best = n;
    for (std::size_t p = 0; p < n; ++p)
      if (at[p] < pieces[p].key.size() && (best == n || pieces[p].key[at[p]] < pieces[best].key[at[best]])) best = p;
    if (best == n) break;
    const std::uint64_t key = pieces[best].key[at[best]];
    const std::uint32_t v = static_cast<std::uint32_t>(out.position.size());
    out.position.push_back(pieces[best].position[at[best]]);
    out.normal.push_back(pieces[best].normal[at[best]]);
    out.rgba.push_back(pieces[best].rgba[at[best]]);
    for (std::size_t p = 0; p < n; ++p) {
      if (at[p] >= pieces[p].key.size() || pieces[p].key[at[p]] != key) continue;
      const std::size_t k = at[p]++;
      if (pieces[p].position[k] != out.position[v] || pieces[p].normal[k] != out.normal[v] || pieces[p].rgba[k] != out.rgba[v])
        throw std::logic_error("two ranks computed the surface vertex of edge key " + std::to_string(key) + " differently");
      id[p][k] = v;
    }
  }
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t k = 1; k < pieces[p].key.size(); ++k)
      if (pieces[p].key[k] <= pieces[p].key[k - 1]) throw std::logic_error("a piece's vertices out of key order");
  // Triangles by their tetrahedron (no tetrahedron is two ranks' own), each piece's in order.
  std::fill(at.begin(), at.end(), 0);
  for (;;) {
    std::size_t best = n;
    for (std::size_t p = 0; p < n; ++p)
      if (at[p] < pieces[p].triangle_tet.size() &&
          (best == n || pieces[p].triangle_tet[at[p]] < pieces[best].triangle_tet[at[best]]))
        best = p;
    if (best == n) break;
    const SectionPiece& from = pieces[best];
    const std::size_t t = at[best]++;
    for (int k = 0; k < 3; ++k) out.triangles.push_back(id[best][from.triangles[3 * t + k]]);
    out.triangle_tet.push_back(static_cast<std::int32_t>(from.triangle_tet[t]));
  }
  // Each piece's cut tetrahedra are in order: merged, not sorted (a sort was half the merge's time).
  for (const SectionPiece& p : pieces) {
    const auto middle = static_cast<std::ptrdiff_t>(out.active_tets.size());
    out.active_tets.insert(out.active_tets.end(), p.active_tets.begin(), p.active_tets.end());
    std::inplace_merge(out.active_tets.begin(), out.active_tets.begin() + middle, out.active_tets.end());
  }
  return out;
}

}  // namespace hs
