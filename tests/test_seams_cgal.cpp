// CGAL as the oracle of the seam construction (docs/DESIGN.md, "The seams"): on the flat
// 3-torus (a cube with its opposite faces translated onto each other), the seams' Delaunay
// triangulation is CGAL's Periodic_3_Delaunay_triangulation_3 of the same points in general
// position, tetrahedron for tetrahedron.
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Periodic_3_Delaunay_triangulation_3.h>
#include <CGAL/Periodic_3_Delaunay_triangulation_traits_3.h>
#include <CGAL/Periodic_3_triangulation_ds_vertex_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <map>

#include "meshing/rng.h"
#include "meshing/seam_delaunay.h"
#include "test_support.h"

namespace hs {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Traits = CGAL::Periodic_3_Delaunay_triangulation_traits_3<K>;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<
    int, Traits, CGAL::Triangulation_vertex_base_3<Traits, CGAL::Periodic_3_triangulation_ds_vertex_base_3<>>>;
using CellBase = CGAL::Triangulation_cell_base_3<Traits, CGAL::Periodic_3_triangulation_ds_cell_base_3<>>;
using Periodic = CGAL::Periodic_3_Delaunay_triangulation_3<
    Traits, CGAL::Triangulation_data_structure_3<VertexBase, CellBase>>;

using Quad = std::array<int, 4>;

Quad sorted(Quad q) {
  std::sort(q.begin(), q.end());
  return q;
}

TEST(SeamsCgal, TheFlatTorusIsCgalsPeriodicDelaunayTriangulation) {
  for (const int n : {400, 3000}) {
    const double side = 2.0 * M_PI;
    Rng rng(test::seed() + std::uint64_t(n));
    std::vector<glm::dvec3> sites(static_cast<std::size_t>(n));
    for (auto& p : sites) p = glm::dvec3(rng.uniform(0, side), rng.uniform(0, side), rng.uniform(0, side));
    BoxFaces box;
    box.lo = glm::dvec3(0.0);
    box.hi = glm::dvec3(side);
    const SeamTriangulation ours = delaunay_across_seams(box, sites);

    Periodic cgal(Periodic::Iso_cuboid(0, 0, 0, side, side, side));
    for (int i = 0; i < n; ++i) cgal.insert(Periodic::Point(sites[i].x, sites[i].y, sites[i].z))->info() = i;
    ASSERT_TRUE(cgal.is_triangulation_in_1_sheet()) << n << " points";

    // The same tetrahedra, each class once: as multisets of their four sites (on a coarse mesh
    // two classes may share their sites and differ in their copies).
    std::map<Quad, int> want, got;
    for (auto c = cgal.cells_begin(); c != cgal.cells_end(); ++c)
      ++want[sorted({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()})];
    for (std::size_t t = 0; t < ours.tets.size() / 4; ++t)
      ++got[sorted({ours.tets[4 * t], ours.tets[4 * t + 1], ours.tets[4 * t + 2], ours.tets[4 * t + 3]})];
    EXPECT_EQ(ours.tets.size() / 4, std::size_t(cgal.number_of_cells())) << n << " points";
    EXPECT_TRUE(got == want) << n << " points: " << got.size() << " site sets against CGAL's " << want.size();
  }
}

}  // namespace
}  // namespace hs
