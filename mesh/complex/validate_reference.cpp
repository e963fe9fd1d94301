// The reference validator: every invariant checked one at a time, on one thread, on the
// TetComplex's own arrays, in the order validate.h states; the first failure named. The linear
// passes of complex/validate.cpp agree with it on every complex (tests/test_validate.cpp) and
// hand a complex they refuse to it, so that a refusal names the same first broken invariant
// whatever the thread count.
#include <algorithm>
#include <cmath>
#include <vector>

#include "common/perm_code.h"
#include "common/tnext.h"
#include "complex/cell_tuple.h"
#include "complex/union_find.h"
#include "complex/validate.h"
#include "complex/validate_detail.h"

namespace hs {

namespace {

using validate_detail::format_half;
using validate_detail::search_orientation;
using validate_detail::set_failure;

class Checker {
 public:
  explicit Checker(const TetComplex& c) : c_(c) {}

  Validation run() {
    Topology& top = result_.topology;
    top.vertices = c_.num_vertices();
    top.tets = c_.num_tets();
    if (!structure() || !edges() || !owners() || !simplicial() || !links() || !orientation()) return result_;
    top.euler = top.vertices - top.edges + top.facets - top.tets;
    if (top.closed && top.euler != 0)
      return fail(-1, -1, "Euler characteristic is " + std::to_string(top.euler) +
                              ", a closed 3-manifold has 0");
    if (!top.closed) {
      // The boundary is a closed surface of the boundary facets: chi = V - 3F/2 + F.
      std::vector<char> on(static_cast<std::size_t>(c_.num_vertices()), 0);
      for (std::int64_t t = 0; t < c_.num_tets(); ++t)
        for (int i = 0; i < 4; ++i)
          if (c_.neighbour(t, i) < 0)
            for (int j = 0; j < 4; ++j)
              if (j != i) on[c_.vertex(t, j)] = 1;
      top.boundary_vertices = std::count(on.begin(), on.end(), 1);
      top.boundary_euler = top.boundary_vertices - 3 * top.boundary_facets / 2 + top.boundary_facets;
      if (2 * top.euler != top.boundary_euler)
        return fail(-1, -1, "Euler characteristic is " + std::to_string(top.euler) + ", a 3-manifold with " +
                                "boundary has half its boundary's (" + std::to_string(top.boundary_euler) + ")");
    }
    return result_;
  }

  Validation structure_only() {
    result_.topology.vertices = c_.num_vertices();
    result_.topology.tets = c_.num_tets();
    structure();
    return result_;
  }

 private:
  Validation fail(std::int64_t t, int f, const std::string& what) { return set_failure(result_, t, f, what); }

  // What the engine relies on to stay within its arrays: sizes, ranges, codes, distinct
  // vertices, finite geometry, and glued facets that agree from both sides.
  bool structure() { return sizes() && geometry() && facets(); }

  bool geometry() {
    const std::int64_t V = c_.num_vertices();
    auto finite = [](const glm::vec4& x) {
      return std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) && std::isfinite(x.w);
    };
    for (std::int64_t v = 0; v < V; ++v) {
      if (!finite(c_.position[v]))
        return fail(-1, -1, "vertex " + std::to_string(v) + ": position is not finite"), false;
      if (!c_.param.empty() && !(std::isfinite(c_.param[v].x) && std::isfinite(c_.param[v].y) &&
                                 std::isfinite(c_.param[v].z)))
        return fail(-1, -1, "vertex " + std::to_string(v) + ": param is not finite"), false;
      if (!c_.normal4.empty()) {
        if (!finite(c_.normal4[v]))
          return fail(-1, -1, "vertex " + std::to_string(v) + ": normal4 is not finite"), false;
        const glm::vec4& n = c_.normal4[v];
        if (n.x * n.x + n.y * n.y + n.z * n.z + n.w * n.w < 1e-12f) ++result_.topology.zero_normals;
      }
    }
    return true;
  }

  bool sizes() {
    const std::int64_t T = c_.num_tets(), V = c_.num_vertices();
    if (T == 0) return fail(-1, -1, "the complex has no tetrahedra"), false;
    if (T > (std::int64_t(1) << 29)) return fail(-1, -1, "more than 2^29 tetrahedra"), false;
    if (c_.tet_vertices.size() % 4 != 0 || c_.adj.size() != c_.tet_vertices.size() ||
        c_.pmt.size() != c_.tet_vertices.size())
      return fail(-1, -1, "tetrahedron arrays have inconsistent sizes"), false;
    if ((!c_.param.empty() && static_cast<std::int64_t>(c_.param.size()) != V) ||
        (!c_.normal4.empty() && static_cast<std::int64_t>(c_.normal4.size()) != V))
      return fail(-1, -1, "vertex arrays have inconsistent sizes"), false;
    for (std::int64_t t = 0; t < T; ++t) {
      for (int i = 0; i < 4; ++i) {
        std::int32_t v = c_.vertex(t, i), u = c_.neighbour(t, i);
        if (v < 0 || v >= V)
          return fail(t, i, "vertex id " + std::to_string(v) + " out of range"), false;
        if (u < -1 || u >= T)
          return fail(t, i, "neighbour id " + std::to_string(u) + " out of range"), false;
        if (!Perm::is_valid_code(c_.gluing(t, i).code()))
          return fail(t, i, "gluing code " + std::to_string(c_.gluing(t, i).code()) +
                                " is not a permutation"), false;
        for (int j = 0; j < i; ++j)
          if (c_.vertex(t, j) == v)
            return fail(t, i, "repeats vertex " + std::to_string(v) + " (labels " +
                                  std::to_string(j) + " and " + std::to_string(i) + ")"), false;
      }
    }
    return true;
  }

  bool facets() {
    Topology& top = result_.topology;
    const std::int64_t T = c_.num_tets();
    for (std::int64_t t = 0; t < T; ++t) {
      for (int i = 0; i < 4; ++i) {
        std::int32_t u = c_.neighbour(t, i);
        if (u < 0) { ++top.boundary_facets; continue; }
        Perm s = c_.gluing(t, i);
        int back = s[i];
        if (c_.neighbour(u, back) != t)
          return fail(t, i, "adjacency is not reciprocal: facet " + std::to_string(back) +
                                " of neighbour " + std::to_string(u) + " points to " +
                                std::to_string(c_.neighbour(u, back))), false;
        if (c_.gluing(u, back) != s.inverse())
          return fail(t, i, "gluing " + s.str() + " and the neighbour's " +
                                c_.gluing(u, back).str() + " are not inverse"), false;
        for (int j = 0; j < 4; ++j)
          if (j != i && c_.vertex(u, s[j]) != c_.vertex(t, j))
            return fail(t, i, "label " + std::to_string(j) + " (vertex " +
                                  std::to_string(c_.vertex(t, j)) + ") meets label " +
                                  std::to_string(s[j]) + " of neighbour " + std::to_string(u) +
                                  " (vertex " + std::to_string(c_.vertex(u, s[j])) + ")"), false;
      }
    }
    top.closed = top.boundary_facets == 0;
    top.facets = (4 * T + top.boundary_facets) / 2;
    return true;
  }

  // Walks every edge class with tnext; counts edge ends per vertex for the link check.
  bool edges() {
    Topology& top = result_.topology;
    const std::int64_t T = c_.num_tets();
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(T), 0);
    owners_.assign(static_cast<std::size_t>(T), 0);
    ends_.assign(static_cast<std::size_t>(c_.num_vertices()), 0);
    edge_ends_.reserve(static_cast<std::size_t>(T + T / 4 + 16));  // about 1.15 T edges in a 3-manifold
    top.min_edge_degree = T > 0 ? 1 << 30 : 0;
    auto edge_bit = [](const CellTuple& a) {
      return static_cast<std::uint8_t>(1u << local_edge_index(a.labels[0], a.labels[1]));
    };
    for (std::int64_t t = 0; t < T; ++t) {
      for (int e = 0; e < 6; ++e) {
        if (seen[t] & (1u << e)) continue;
        // The first flag of a ring in tetrahedron order: its owner (every earlier flag was
        // marked by the walk of its own ring).
        owners_[t] |= static_cast<std::uint8_t>(1u << e);
        const CellTuple start{static_cast<std::int32_t>(t), edge_tuple_labels(e)};
        const std::int32_t va = c_.vertex(t, start.labels[0]), vb = c_.vertex(t, start.labels[1]);
        int degree = 0;
        bool open = false;
        around_.clear();
        std::int32_t ends[2] = {-1, -1};  // the third vertices of the boundary facets at an open ring's ends
        for (int pass = 0; pass < 2 && (pass == 0 || open); ++pass) {
          CellTuple a = start, last = start;
          if (pass == 1) {  // the other way from the start: its labels p2, p3 swapped
            last = CellTuple{start.tet, start.labels * Perm(0, 1, 3, 2)};
            a = tnext(c_, last);
          }
          while (a.tet >= 0) {
            if (seen[a.tet] & edge_bit(a)) {
              if (pass == 0 && a == start && degree > 0) break;  // the ring closed
              return fail(t, e, "the ring of tetrahedra around edge " + std::to_string(va) +
                                    "-" + std::to_string(vb) + " does not close (tetrahedron " +
                                    std::to_string(a.tet) + " is reached twice)"), false;
            }
            if (c_.vertex(a.tet, a.labels[0]) != va || c_.vertex(a.tet, a.labels[1]) != vb)
              return fail(a.tet, -1, "tnext around edge " + std::to_string(va) + "-" +
                                         std::to_string(vb) + " reached a tetrahedron without "
                                         "that edge"), false;
            seen[a.tet] |= edge_bit(a);
            around_.push_back(c_.vertex(a.tet, a.labels[2]));
            around_.push_back(c_.vertex(a.tet, a.labels[3]));
            ++degree;
            last = a;
            a = tnext(c_, a);
          }
          if (a.tet < 0) ends[pass] = c_.vertex(last.tet, last.labels[2]);
          if (pass == 0 && a.tet < 0) open = true;
        }
        // The facets around the edge are (va, vb, x) for the vertices x of its tetrahedra other
        // than va, vb; each x is in two of them (one at an end of an open ring), so an x seen
        // more often means two different facets with the same three vertices.
        // At an open ring's ends, the boundary facets' third vertices appear once each.
        std::sort(around_.begin(), around_.end());
        std::int32_t twice = -1;
        for (std::size_t k = 2; k < around_.size(); ++k)
          if (around_[k] == around_[k - 2]) twice = around_[k];
        for (const std::int32_t x : ends)
          if (x >= 0 && std::upper_bound(around_.begin(), around_.end(), x) -
                                std::lower_bound(around_.begin(), around_.end(), x) != 1)
            twice = x;
        if (twice >= 0)
          return fail(t, e, "two different facets have vertices " + std::to_string(va) + ", " + std::to_string(vb) +
                                ", " + std::to_string(twice) + " (the engine slices simplicial complexes)"), false;
        ++top.edges;
        ++ends_[va];
        ++ends_[vb];
        edge_ends_.push_back({std::min(va, vb), static_cast<std::uint32_t>(std::max(va, vb)), t});
        top.edge_degree_sum += degree;
        top.min_edge_degree = std::min(top.min_edge_degree, degree);
        top.max_edge_degree = std::max(top.max_edge_degree, degree);
      }
    }
    top.mean_edge_degree = top.edges > 0 ? double(top.edge_degree_sum) / double(top.edges) : 0.0;
    return true;
  }

  // The owner masks a loaded file holds (the engine reads them) against the rings' first flags.
  bool owners() {
    if (c_.owner_mask.empty()) return true;
    if (c_.owner_mask.size() != owners_.size())
      return fail(-1, -1, "owner masks: " + std::to_string(c_.owner_mask.size()) + " for " +
                              std::to_string(owners_.size()) + " tetrahedra"), false;
    for (std::size_t t = 0; t < owners_.size(); ++t)
      if (c_.owner_mask[t] != owners_[t])
        return fail(static_cast<std::int64_t>(t), -1, "owner mask " + std::to_string(c_.owner_mask[t]) +
                                                          ", the first tetrahedra of its edges' rings give " +
                                                          std::to_string(owners_[t])), false;
    return true;
  }

  // No two edges with the same two vertices (two facets with the same three are found around
  // their edges, in edges()): the section is welded by edge, so such a complex would give one
  // surface edge to four triangles. The edges are bucketed by their lower vertex (a counting
  // sort: O(T)), and each bucket, a few edges, is sorted by the higher one.
  bool simplicial() {
    const std::int64_t V = c_.num_vertices();
    std::vector<std::uint32_t> start(static_cast<std::size_t>(V) + 1, 0);
    for (const EdgeEnds& e : edge_ends_) ++start[e.lo + 1];
    for (std::int64_t v = 0; v < V; ++v) start[v + 1] += start[v];
    std::vector<std::uint32_t> order(edge_ends_.size());
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::uint32_t k = 0; k < order.size(); ++k) order[fill[edge_ends_[k].lo]++] = k;
    }
    const auto by_hi = [&](std::uint32_t x, std::uint32_t y) { return edge_ends_[x].hi < edge_ends_[y].hi; };
    const auto same_hi = [&](std::uint32_t x, std::uint32_t y) { return edge_ends_[x].hi == edge_ends_[y].hi; };
    for (std::int64_t v = 0; v < V; ++v) {
      const auto first = order.begin() + start[v], last = order.begin() + start[v + 1];
      std::sort(first, last, by_hi);
      const auto it = std::adjacent_find(first, last, same_hi);
      if (it == last) continue;
      const EdgeEnds& e = edge_ends_[*(it + 1)];
      return fail(e.tet, -1, "two different edges join vertices " + std::to_string(e.lo) + " and " +
                                 std::to_string(e.hi) + " (the engine slices simplicial complexes)"), false;
    }
    edge_ends_.clear();
    edge_ends_.shrink_to_fit();
    return true;
  }

  // Link of vertex v: its corners (tetrahedron, label) joined across facets. It must be one
  // component with Euler characteristic 2 (a sphere), or 1 with boundary (a disc).
  bool links() {
    const std::int64_t T = c_.num_tets(), V = c_.num_vertices();
    // 4T corners; ids fit 32 bits since the file format holds at most 2^29 tetrahedra.
    BasicDisjointSets<std::int32_t> corners(4 * T);
    std::vector<std::int64_t> link_tris(V, 0), link_boundary_edges(V, 0);
    for (std::int64_t t = 0; t < T; ++t)
      for (int i = 0; i < 4; ++i) {
        ++link_tris[c_.vertex(t, i)];
        std::int32_t u = c_.neighbour(t, i);
        for (int j = 0; j < 4; ++j) {
          if (j == i) continue;
          if (u < 0) ++link_boundary_edges[c_.vertex(t, j)];
          else corners.unite(4 * t + j, 4 * static_cast<std::int64_t>(u) + c_.gluing(t, i)[j]);
        }
      }
    std::vector<std::int64_t> root(V, -1);
    for (std::int64_t t = 0; t < T; ++t)
      for (int i = 0; i < 4; ++i) {
        std::int32_t v = c_.vertex(t, i);
        std::int64_t r = corners.find(4 * t + i);
        if (root[v] < 0) root[v] = r;
        else if (root[v] != r)
          return fail(t, i, "the link of vertex " + std::to_string(v) +
                                " is not connected"), false;
      }
    for (std::int64_t v = 0; v < V; ++v) {
      if (root[v] < 0) return fail(-1, -1, "vertex " + std::to_string(v) + " is in no tetrahedron"), false;
      // chi = V_link - E_link + F_link with E_link = (3 F_link + boundary edges) / 2.
      std::int64_t twice_chi = 2 * ends_[v] - link_tris[v] - link_boundary_edges[v];
      std::int64_t expected = link_boundary_edges[v] > 0 ? 2 : 4;
      if (twice_chi != expected)
        return fail(-1, -1, "the link of vertex " + std::to_string(v) + " has Euler characteristic " +
                                format_half(twice_chi) + ", not that of a " +
                                (expected == 4 ? "sphere" : "disc")), false;
    }
    result_.topology.manifold = true;
    return true;
  }

  // Orientable: a 2-colouring of tetrahedra (flip or not) that makes every gluing odd. An
  // orientable complex must be oriented as stored (every gluing odd: the section's triangles
  // follow each tetrahedron's own orientation); a non-orientable one is accepted, with a loop
  // of tetrahedra around which orientation reverses as the witness.
  bool orientation() {
    Topology& top = result_.topology;
    const std::int64_t T = c_.num_tets();
    search_orientation(T, [&](std::int64_t t, int i, std::int64_t& u, bool& even) {
      u = c_.neighbour(t, i);
      even = u >= 0 && c_.gluing(t, i).sign() > 0;
      return u >= 0;
    }, top);
    std::int64_t even = 0, first_t = -1;
    int first_i = -1;
    for (std::int64_t t = 0; t < T; ++t)
      for (int i = 0; i < 4; ++i)
        if (c_.neighbour(t, i) >= 0 && c_.gluing(t, i).sign() > 0 && even++ == 0) first_t = t, first_i = i;
    top.oriented = even == 0;
    if (top.orientable && !top.oriented)
      return fail(first_t, first_i, "orientation is not consistent: gluing " + c_.gluing(first_t, first_i).str() +
                                        " is even"), false;
    return true;
  }

  const TetComplex& c_;
  Validation result_;
  std::vector<std::int64_t> ends_;
  std::vector<std::uint8_t> owners_;  // per tetrahedron: the edges whose ring starts there
  struct EdgeEnds {
    std::int32_t lo;
    std::uint32_t hi;
    std::int64_t tet;
  };
  std::vector<EdgeEnds> edge_ends_;  // one per edge ring: its vertices and a tetrahedron on it
  std::vector<std::int32_t> around_;  // the other vertices of the tetrahedra around one edge
};

}  // namespace

Validation validate_reference(const TetComplex& c) { return Checker(c).run(); }

Validation check_structure(const TetComplex& c) { return Checker(c).structure_only(); }

}  // namespace hs
