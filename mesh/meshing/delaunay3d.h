// The Delaunay tetrahedralization of a point set in R^3, unconstrained: the one step of the
// seam construction (meshing/seam_delaunay.h) that every Lloyd iteration and sliver round
// repeats. Two libraries do it: CGAL's Delaunay_triangulation_3 (inserting on every thread
// through TBB where CGAL was built with it) and TetGen (-zQ). Both are exact in their
// predicates; for points in general position the Delaunay tetrahedralization is unique, so
// both give the same tetrahedra (tests/test_seams_cgal.cpp checks it), and the result is put
// in one canonical order so that nothing downstream depends on which library, or which
// thread, found a tetrahedron first.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "files/huge_pages.h"
#include "meshing/spatial_order.h"

namespace hs {

enum class Triangulator {
  kCgal,    // CGAL, on `threads` threads (the default where CGAL is built in)
  kTetGen,  // TetGen, one thread
};

// The default: CGAL where the build has it, else TetGen.
Triangulator default_triangulator();
// "cgal" or "tetgen"; parse_triangulator throws std::invalid_argument on anything else, or on
// "cgal" in a build without CGAL.
std::string triangulator_name(Triangulator t);
Triangulator parse_triangulator(const std::string& name);

// Tetrahedra as point indices, on huge pages: at a million points they are 110 MB, and
// faulting that in 4 KiB pages cost this VM a quarter of a second.
using TetQuads = HugeArray<Quad>;

// The Delaunay tetrahedra of `points` (at least 4, not all coplanar), in canonical order: each tetrahedron's indices ascending, the tetrahedra sorted
// lexicographically (so orientation is the caller's to fix). Degenerate (cospherical) sets
// get whatever tetrahedralization the library's symbolic perturbation picks; CGAL's does not
// depend on the insertion order. Throws std::invalid_argument for fewer than 4 points,
// std::runtime_error for coplanar points or when the library fails (TetGen's code, out of
// memory) or finds no tetrahedron.
TetQuads delaunay_tetrahedra(const std::vector<glm::dvec3>& points, Triangulator with, unsigned threads);

}  // namespace hs
