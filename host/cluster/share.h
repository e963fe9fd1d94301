// One rank's share of a complex in a distributed run (docs/DESIGN.md, "Virtual processors on
// ranks"): its own tetrahedra (cluster/deal.h) and the ghost layer around their edges, as a
// complex of its own that the engine slices like any other; its section's triangles of its own
// tetrahedra, keyed so that the ranks' pieces merge into the single process's section, the
// same triangles and vertices in the same order, bit for bit.
//
// The rows of the whole complex come through ComplexRows, so a rank reads the tetrahedra and
// vertices it needs and no others.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec4.hpp>

#include "cluster/deal.h"
#include "complex/complex.h"
#include "engine/engine.h"
#include "engine/resident.h"
#include "engine/surface.h"

namespace hs {

// Rows of the whole complex, read one at a time (from memory, or from a file by ranges).
class ComplexRows {
 public:
  virtual ~ComplexRows() = default;
  virtual std::int64_t num_tets() const = 0;
  virtual std::int64_t num_vertices() const = 0;
  // Tetrahedron t's vertex ids and gluing words (complex/device_form.h).
  virtual void tet(std::int64_t t, std::int32_t vertices[4], std::uint32_t glue[4]) const = 0;
  // Vertex v's position and 4-normal.
  virtual void vertex(std::int64_t v, glm::vec4& position, glm::vec4& normal4) const = 0;
  virtual bool exact_normals() const = 0;
  // Whether the whole complex has an even gluing (a share may have none of them): the section's
  // hue is then folded on every rank.
  virtual bool non_orientable() const = 0;
};

// The rows of a complex in memory, in the device form. Precondition: the arrays outlive it and
// passed check_device_structure.
std::unique_ptr<ComplexRows> rows_of(const DeviceArrays& d, bool exact_normals);

struct RankShare {
  int rank = 0;
  Deal deal;
  // Its own tetrahedra and the ghost layer (every tetrahedron around an edge of its own), in
  // the whole complex's order, resident in the device form as the engine holds a complex (34
  // bytes per tetrahedron, 32 per vertex); a gluing to a tetrahedron it does not hold is a
  // boundary facet. Null for a rank the deal gave nothing.
  std::shared_ptr<const ResidentComplex> resident;
  std::vector<std::int64_t> global_tet;     // of each local tetrahedron
  std::vector<std::int64_t> global_vertex;  // of each local vertex
  std::int64_t own = 0;                      // how many of its tetrahedra are its own
  bool non_orientable = false;               // of the whole complex

  std::int64_t num_tets() const { return static_cast<std::int64_t>(global_tet.size()); }
  bool owns(std::int64_t local_tet) const { return deal.rank_of(global_tet[local_tet]) == rank; }
};

// The ghost layer a share holds: the rings around its own tetrahedra's edges (what a slice's
// router and welding read), or also the stars of their vertices (what the lower links of the
// timeline's critical points read: every tetrahedron around each vertex of an own tetrahedron).
enum class ShareHalo { Edges, VertexStars };

// The share of `rank`: its tetrahedra by the deal, then the rings around each of their edges
// walked on the rows (every tetrahedron met joins the ghost layer), with VertexStars the stars
// of their vertices too (walked through the facets around each vertex), then the vertices of
// all of them; what it holds is marked in bitmaps over the whole complex's tetrahedra and
// vertices (a bit each), the rows read as the walks ask for them. Throws std::invalid_argument
// where the share fails the engine's guard. Precondition: the rows passed check_device_structure.
RankShare make_share(const ComplexRows& rows, const Deal& deal, int rank, ShareHalo halo = ShareHalo::Edges);

// The vertices whose lower links this rank reports (a VertexStars share): those whose star's
// lowest tetrahedron is its own, whose stars it holds whole; every vertex of the complex is one
// rank's. Local vertex ids, increasing.
std::vector<std::int32_t> reported_vertices(const RankShare& share);

// An engine over the share (the whole complex's orientation kept: see ComplexRows), delivering
// the vertex owners that own_piece keys by.
// Precondition: own > 0 (a rank the deal gave no tetrahedra slices nothing).
std::unique_ptr<Engine> make_share_engine(const RankShare& share, const EngineOptions& options = {});

// A rank's piece of a section: the triangles of its own tetrahedra (in tetrahedron order), their
// vertices keyed by the edge each lies on, as its owner names it in the whole complex (owner
// tetrahedron << 3 | local edge: the order in which the single process numbers them), in key
// order.
struct SectionPiece {
  std::vector<std::uint64_t> key;       // per vertex of the piece
  std::vector<glm::vec4> position, normal;
  std::vector<std::uint32_t> rgba;
  std::vector<std::uint32_t> triangles;      // three piece vertex ids each
  std::vector<std::int64_t> triangle_tet;    // global
  std::vector<std::int64_t> active_tets;     // its own cut tetrahedra, global, in order
};

// The piece of a section that the share's engine (make_share_engine) sliced into `s`. Throws
// std::logic_error where `s` lacks its vertex owners (an engine not made for the share).
SectionPiece own_piece(const RankShare& share, const Surface& s);

// The pieces of all ranks as the single process's section: vertices in key order (one per key,
// the ranks that share an edge compute it alike), triangles and cut tetrahedra in the order of
// their tetrahedra, in one pass over the pieces. Throws std::logic_error where two pieces
// disagree on a shared vertex or a piece is out of order.
Surface merge_pieces(const std::vector<SectionPiece>& pieces);

}  // namespace hs
