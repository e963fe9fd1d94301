// The Delaunay triangulation of a box with identified faces, across its seams (docs/DESIGN.md,
// "The seams"): the sites near each identified face are copied through the face pairings, the
// augmented set is triangulated without constraints (meshing/delaunay3d.h), and each tetrahedron is kept
// once per class, the copy whose lowest site is an original. The faces of a free axis are the
// hull of the sites there (the sites on them are the caller's), so they need no constraint
// either.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "files/threads.h"
#include "meshing/box_motions.h"
#include "meshing/delaunay3d.h"
#include "meshing/model.h"

namespace hs {

struct SeamOptions {
  // The triangulation is Delaunay in the constant metric diag(scale)^2 on P: lengths along
  // axis k are multiplied by scale[k] (all > 0) before the triangulator sees the points.
  glm::dvec3 scale{1.0};
  // When set, centroids[i] receives the centroid of site i's Voronoi cell (the same metric),
  // weighted by this density at the centroids of the Delaunay tetrahedra around the site
  // (evaluated at points of P; called from two threads at once).
  std::function<double(const glm::dvec3&)> centroid_weight;
  Triangulator triangulator = default_triangulator();
  // The triangulator's threads, and the scan's (at most two). The result is the same for any
  // count.
  unsigned threads = hardware_threads();
};

struct SeamTriangulation {
  std::vector<std::int32_t> tets;  // 4 site ids per tetrahedron, positively oriented in P
  // Where each corner of each tetrahedron lies: motions[corner_motion[4t+i]] applied to its
  // site (index 0 is the identity). A tetrahedron across a seam has corners in copies of P.
  std::vector<Motion> motions;
  std::vector<std::uint8_t> corner_motion;
  std::vector<glm::dvec3> centroids;  // when SeamOptions::centroid_weight is set
  std::int64_t copies = 0;            // copies of sites the last attempt triangulated with them
  Triangulator triangulator = default_triangulator();  // the library that found the tetrahedra
  glm::dvec3 corner(const BoxFaces& box, const std::vector<glm::dvec3>& sites, std::int64_t t, int i) const {
    return motions[corner_motion[4 * t + i]].apply(box, sites[tets[4 * t + i]]);
  }
};

// The mesh is too coarse for the gluing: a tetrahedron would join two copies of one site, or
// the copies around P would have to reach past the next copy of P.
struct TooCoarseForSeams : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The triangulation of P (sites in P: along identified axes in [lo, hi), along free ones in
// [lo, hi], with sites on the free faces, their edges and corners where the caller wants P's
// hull). Every kept tetrahedron's circumsphere is checked to lie where all copies are present,
// and the kept volume to equal P's; the copies' margin grows (from three and a half mean spacings) until
// both hold. Throws TooCoarseForSeams as above, std::runtime_error when the triangulator fails or no
// margin works, std::invalid_argument for fewer than 4 sites or a scale that is not positive.
SeamTriangulation delaunay_across_seams(const BoxFaces& box, const std::vector<glm::dvec3>& sites,
                                        const SeamOptions& options = {});

}  // namespace hs
