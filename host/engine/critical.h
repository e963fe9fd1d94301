// Critical points of a height function on the complex (docs/DESIGN.md, "The topology
// timeline"): the vertices whose lower link is not a disc, after Banchoff's critical point
// theory for piecewise linear functions. Each is found by one virtual processor per vertex on
// either path (Engine::vertex_links); this is the host's reading of its link code.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/engine.h"
#include "engine/hyperplane.h"

namespace hs {

struct CriticalPoint {
  std::int32_t vertex = -1;
  float offset = 0.0f;    // its height n.x (ties broken by vertex id)
  bool boundary = false;  // on the boundary of a manifold with boundary
  // Interior: the k of the one nonzero reduced Betti number b_{k-1} of the lower link (0: a
  // minimum, 3: a maximum), -1 when several are nonzero (a degenerate vertex). Boundary: the
  // index of h on the boundary surface (0, 1, 2) where the lower link meets the boundary circle
  // in anything but one arc; otherwise as for an interior vertex.
  int index = -1;
  int multiplicity = 0;  // the sum of the reduced Betti numbers that make it critical
  std::array<int, 4> lower_betti{};     // reduced Betti numbers of the lower link, dims -1..2
  std::array<int, 3> boundary_betti{};  // of its part on the boundary circle, dims -1..1
  // What crossing it upwards does to the section's Euler characteristic: 2 (1 - chi(K-)),
  // less (1 - chi(K- n C)) on the boundary. +2 for index 0 and 2, -2 for 1 and 3, times the
  // multiplicity, on a closed manifold.
  int euler_change = 0;
};

// Reads one link code (kernels/common/lower_link.h) of vertex v at height `offset`: nothing for a
// regular vertex. Throws std::logic_error for an overflow code (the engine finishes those).
std::optional<CriticalPoint> classify_link(std::uint32_t code, std::int32_t vertex, float offset);

// Every critical vertex of h.normal . x, in increasing (height, id) order. Throws
// std::invalid_argument for a complex without tetrahedra.
std::vector<CriticalPoint> find_critical_points(Engine& engine, const Hyperplane& h);

}  // namespace hs
