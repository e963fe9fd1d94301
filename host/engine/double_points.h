// Double points of the resident complex (docs/DESIGN.md, "Self-intersections"): the pairs of
// tetrahedra that share no vertex and whose images in R^4 meet, each with the convex polygon
// where they meet. The candidate search runs one virtual processor per tetrahedron over a
// tree of the tetrahedra's boxes built here, the exact test one per candidate pair
// (kernels/common/double_point.h); Engine::double_pairs runs both on either path.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "common/double_point.h"
#include "engine/resident.h"

namespace hs {

// The positions the self-check examines: each vertex moved by a fixed pseudo-random vector (a
// hash of its id) of at most kDoublePointJitter times the median edge length in each
// coordinate. Symmetric models put vertices of different sheets in exactly one hyperplane (the
// faces of a spun model are flat 3-planes that both sheets meet), and the exact tests of such
// coplanar faces decide "touching" differently from pair to pair; the jitter makes every
// configuration generic, the same for every pair (it is per vertex), and moves the double
// points by far less than the mesh's chord error (docs/DESIGN.md, "Self-intersections").
inline constexpr float kDoublePointJitter = 1e-3f;
std::vector<hs_float4> jittered_positions(const ResidentArray<hs_float4>& pos, const ResidentArray<hs_int4>& tets);

// The tree the candidate search walks (kernels/common/double_point.h): each tetrahedron's box
// and the boxes of the complete binary tree over leaves of HS_DP_LEAF consecutive tetrahedra.
struct DoublePointIndex {
  hs_dp_tree tree{};
  std::vector<hs_float4> box;       // lo, hi of tetrahedron t at 2t, 2t + 1
  std::vector<hs_float4> node_box;  // lo, hi of node i at 2i, 2i + 1 (node 0 unused)
  // What the index holds: the two box arrays.
  std::size_t bytes() const;
};

// Builds the tree bottom up: leaf boxes from the tetrahedra, each node the union of its
// children. Preconditions: every id of `tets` indexes `pos`; positions finite (the complex
// file's checks). The tree is as tight as the complex's order is spatial.
DoublePointIndex make_double_point_index(const std::vector<hs_float4>& pos, const ResidentArray<hs_int4>& tets);

// The polygon where tetrahedra a < b meet, vertices in cyclic order, each with its key (the
// two faces that meet there: common/double_point.h).
struct DoublePolygon {
  std::int32_t a = -1, b = -1;
  std::vector<glm::vec4> x;
  std::vector<std::array<std::int32_t, HS_DP_KEY_WORDS>> key;
};

struct DoublePairs {
  std::size_t tets = 0;                 // of the complex
  std::size_t candidates = 0;           // pairs that passed the boxes and the hyperplane tests
  std::vector<DoublePolygon> polygons;  // the pairs that meet, in (a, b) order
  std::size_t index_bytes = 0;          // the tree's memory
  double index_ms = 0.0;                // building the tree (host)
  double search_ms = 0.0;               // candidates and exact tests
};

// What a search finds: how many candidate pairs it tested exactly, and the pairs that meet.
struct DoublePairSearch {
  std::size_t candidates = 0;
  std::vector<std::pair<std::int32_t, std::int32_t>> hits;  // (a, b), a < b, in (a, b) order
};

// The tree's search on the host (hs_dp_search_leaf), for every leaf: what both paths find, the
// hits sorted into (a, b) order.
DoublePairSearch search_double_pairs(const DoublePointIndex& index, const std::vector<hs_float4>& pos,
                                     const ResidentArray<hs_int4>& tets);
// The hits of leaf j's tetrahedra alone, appended to `hits` in walk order; returns its
// candidate count.
std::size_t search_double_pairs_of_leaf(std::uint32_t j, const DoublePointIndex& index, const std::vector<hs_float4>& pos,
                                        const ResidentArray<hs_int4>& tets,
                                        std::vector<std::pair<std::int32_t, std::int32_t>>& hits);
// The leaves the walk runs over: those that hold a tetrahedron.
inline std::uint32_t double_point_leaves(std::size_t tets) {
  return static_cast<std::uint32_t>((tets + HS_DP_LEAF - 1) / HS_DP_LEAF);
}
// The same over every pair of tetrahedra, without the tree (quadratic: for tests of the tree on
// small complexes).
DoublePairSearch brute_force_double_pairs(const std::vector<hs_float4>& pos, const ResidentArray<hs_int4>& tets);

// The exact test of one pair on the host, as both paths run it (empty x when they miss).
DoublePolygon double_polygon(std::int32_t a, std::int32_t b, const std::vector<hs_float4>& pos,
                             const ResidentArray<hs_int4>& tets);

}  // namespace hs
