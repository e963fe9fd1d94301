// Topology of a tet complex and the check of every invariant of docs/DESIGN.md, "The tet
// complex".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "complex/complex.h"

namespace hs {

struct Topology {
  std::int64_t vertices = 0, edges = 0, facets = 0, tets = 0, boundary_facets = 0;
  std::int64_t euler = 0;  // V - E + F - T
  std::int64_t boundary_vertices = 0, boundary_euler = 0;  // of the boundary surface (0 when closed)
  bool closed = false;      // no boundary facet
  bool orientable = false;  // some choice of orientations makes every gluing odd
  std::vector<std::int64_t> orientation_loop;  // non-orientable: tetrahedra of a loop that reverses orientation
  bool oriented = false;    // every gluing permutation is odd as stored
  bool manifold = false;    // edge rings are cycles or paths, vertex links spheres or discs
  int min_edge_degree = 0, max_edge_degree = 0;
  double mean_edge_degree = 0.0;
  std::int64_t edge_degree_sum = 0;  // 6T on a closed complex
  std::int64_t zero_normals = 0;     // vertices whose 4-normal has (almost) zero length
};

struct Validation {
  bool ok = true;
  std::string error;           // the first broken invariant, naming tetrahedron and facet
  std::int64_t tet = -1;       // offending tetrahedron, -1 if none or not applicable
  int facet = -1;              // offending facet (or label), -1 if none or not applicable
  Topology topology;           // filled as far as the checks got
};

// Checks, in this order, stopping at the first failure: at least one tetrahedron, array sizes
// and index ranges, valid permutation codes, four distinct vertices per tetrahedron, finite
// positions, params and 4-normals (4-normals of zero length are counted, not refused), reciprocal adjacency
// (adj[adj[t][i]][pmt[t][i][i]] == t), inverse permutations, matching facet vertices, edge
// rings that close (or, on the boundary, end at boundary facets), a simplicial complex (no two
// edges with the same two vertices, no two facets with the same three), vertex links that are
// connected 2-spheres (discs on the boundary), consistent orientation (every gluing odd) when
// the complex is orientable (a non-orientable one is accepted, with orientation_loop), and
// Euler characteristic 0 for a closed complex, half its boundary's for one with boundary; and,
// where the complex has owner masks (a loaded file's), that they name each ring's first
// tetrahedron.
// Never throws on malformed input.
//
// The checks run as linear passes on the device form (docs/DESIGN.md, "Validation as linear
// passes": the engine's guard, one walk per edge ring, one search of each vertex link, on every
// hardware thread); a complex they refuse is handed to validate_reference, so that the failure
// named is the same first one whatever the thread count.
Validation validate(const TetComplex& c);

// The same checks one at a time on one thread, on the complex's own arrays: the reference the
// linear passes are tested against, and what names their refusals.
Validation validate_reference(const TetComplex& c);

// The complex in the device form (complex/device_form.h, the complex file's arrays): counts
// and pointers to position[V], normal4[V] (may be null), tets[4T], glue[4T]; for validate()
// also param[V] and owner_mask[T] (either may be null: no params, owners not stored).
struct DeviceArrays {
  std::int64_t vertices = 0, tets = 0;
  const glm::vec4* position = nullptr;
  const glm::vec4* normal4 = nullptr;
  const std::int32_t* tet_vertices = nullptr;
  const std::uint32_t* glue = nullptr;
  const glm::vec3* param = nullptr;
  // Params checked where they were read and not kept (a complex file opened for the engine):
  // the first vertex whose param is not finite, -1 for none.
  std::int64_t nonfinite_param = -1;
  const std::uint8_t* owner_mask = nullptr;
};

// validate() on the device form: the same checks, the same topology, the same first failure
// (named by validate_reference on the complex the arrays make; by the guard, where they fail it
// and so make none), on `threads` threads (0: every hardware thread). A null param with nonfinite_param -1 is a complex without params.
Validation validate(const DeviceArrays& d, unsigned threads = 0);

// The engine's guard on the device form, the same checks as check_structure (at least one
// tetrahedron and at most 2^27, vertex ids in range and distinct, gluing words that name a
// tetrahedron and a permutation, finite positions, params (where given) and 4-normals, reciprocal gluings with
// inverse permutations and matching facet vertices), in one linear pass on `threads` threads
// (0: every hardware thread). The first problem in tetrahedron order is reported, whatever the
// thread count. On success the topology has the counts, boundary facets, zero 4-normals and
// `oriented` (no even gluing word). Never throws on malformed input.
Validation check_device_structure(const DeviceArrays& d, unsigned threads = 0);

// The first checks of validate() only, up to matching facet vertices: O(T), what the engine
// needs to stay within its arrays on any input (every tnext step lands on a tetrahedron that
// holds the edge). The engine runs it on every complex it is given. Never throws.
Validation check_structure(const TetComplex& c);

}  // namespace hs

