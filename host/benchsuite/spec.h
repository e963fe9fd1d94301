// One benchmark spec shared by `hyperslice bench`, the Google Benchmark programs and the test
// of `bench --quick` (CLBlast's pattern): which meshes, which hyperplanes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "meshing/rng.h"

namespace hs::bench {

struct MeshSpec {
  std::int64_t sites;
  std::uint64_t seed;
};

struct PlaneSpec {
  std::string name;
  glm::dvec4 normal;
  double offset;
};

// The paper's size, then about 1M and 5.4M tetrahedra; --quick keeps the paper's size.
inline std::vector<MeshSpec> meshes(bool quick) {
  if (quick) return {{6500, 1}};
  return {{6500, 1}, {150000, 1}, {800000, 1}};
}

// Plate 4 (the most tetrahedra cut), Plate 8 (the fewest), and a seeded oblique hyperplane
// through the middle of the 3-torus.
inline std::vector<PlaneSpec> planes() {
  Rng rng(2026);
  glm::dvec4 n(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  n /= glm::length(n);
  return {{"w=2.9", {0, 0, 0, 1}, 2.9}, {"w=6.6", {0, 0, 0, 1}, 6.6}, {"oblique", n, 0.5}};
}

}  // namespace hs::bench
