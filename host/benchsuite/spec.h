// One benchmark spec shared by `hyperslice bench`, the Google Benchmark programs and the test
// of `bench --quick` (CLBlast's pattern): which meshes, which hyperplanes.
#pragma once

#include <cmath>
#include <cstddef>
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

// Isosurfaces of an imported mesh (records with mesh "box"; built with VTK): TetGen's Delaunay
// mesh of the box [0, 2] x [0, 1] x [0, 1] over `points` random points (about 6.7 tetrahedra
// each), the field below on its points, written once by VTK's XML writer as ParaView saves
// (raw appended, zlib) and imported by `hyperslice import --field F` in the run. Quick: about
// 130,000 tetrahedra; else about 5.7 million.
struct IsoSpec {
  std::int64_t points;
  std::uint64_t seed;
};
inline IsoSpec isosurface_mesh(bool quick) { return quick ? IsoSpec{20000, 1} : IsoSpec{850000, 1}; }
inline double isosurface_field(double x, double y, double z) {
  return std::sin(2 * x) + std::cos(3 * y) * z + 0.3 * x * y;
}
// A small isosurface, then two large ones.
inline std::vector<double> isovalues() { return {-0.5, 0.25, 1.0}; }

// Working sets of the load-latency probe (bytes): inside the first caches, then past the few
// MiB of last-level cache this kind of VM gets.
inline std::vector<std::size_t> latency_working_sets(bool quick) {
  if (quick) return {256u << 10, 8u << 20};
  return {256u << 10, 1u << 20, 4u << 20, 16u << 20, 64u << 20};
}

// The speed targets the project measures itself against (on the largest mesh, 800,000 sites;
// `bench` prints each with its value in the run and whether it is met). A target bounds one
// figure of one record: its median ms, its ratio to VTK's record or to the sequential one, or
// a sweep's ratio (independent slices / sweep), or its ratio to VTK with its scalar tree.
struct TargetSpec {
  enum class Figure { Ms, VtkRatio, SerialRatio, SweepRatio, VtkTreeRatio };
  std::string plane;    // the record's plane ("sweep" for a sweep figure)
  std::string backend;  // opencl or serial
  Figure figure;
  bool at_most;         // the figure must be <= bound (else >= bound)
  double bound;
};
inline constexpr std::int64_t kTargetSites = 800000;
inline std::vector<TargetSpec> targets() {
  using F = TargetSpec::Figure;
  return {{"w=2.9", "opencl", F::Ms, true, 7.0},           {"w=2.9", "opencl", F::VtkRatio, false, 6.0},
          {"w=2.9", "opencl", F::SerialRatio, false, 2.5}, {"oblique", "opencl", F::VtkRatio, false, 5.0},
          {"w=6.6", "opencl", F::Ms, true, 0.4},           {"w=6.6", "serial", F::Ms, true, 0.4},
          {"sweep", "opencl", F::SweepRatio, false, 2.0},  {"sweep", "serial", F::SweepRatio, false, 2.0},
          {"w=6.6", "opencl", F::VtkTreeRatio, false, 1.0}, {"w=6.6", "serial", F::VtkTreeRatio, false, 1.0}};
}

}  // namespace hs::bench
