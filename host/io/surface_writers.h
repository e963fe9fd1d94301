// Writers for cross-section surfaces, in the formats other tools read. Each writes by the rules
// of files/atomic_file.h (into `set` when given: several files that land together) and
// throws FileError on failure.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "files/atomic_file.h"
#include "engine/surface.h"

namespace hs {

// What a section is a section of, written with it: VTP field data (ParaView's "Field Data"), a
// PLY comment and an OBJ comment per entry. Texts and names are written on one line (control
// characters replaced).
struct SectionLabels {
  std::vector<std::pair<std::string, double>> numbers;     // e.g. {"isovalue", 0.5}
  // 4-vectors: in VTP one tuple of 4 Float64 components (a ParaView Calculator can use them),
  // in PLY and OBJ comments "name x,y,z,w".
  std::vector<std::pair<std::string, glm::dvec4>> vectors;  // e.g. {"unit_normal", n}
  std::vector<std::pair<std::string, std::string>> texts;  // e.g. {"field", "temperature"}
};

// Each section writer takes the section's self-intersection curves as `lines` (none when null
// or empty): in VTP and OBJ their points follow the surface's vertices, with a zero normal,
// angle 0 and the curve colour, and the segments are written as the format's lines; PLY writes
// them to a file of their own.
//
// PLY, binary little-endian: vertex x y z nx ny nz (float) red green blue (uchar) angle u v s t
// (float; u = s = angle / pi, v = t = 0.5, for readers that keep only texture coordinates,
// under either name); face vertex_indices (uchar count, uint indices). The curves, where given,
// go to a PLY of their own beside it (crossings_path: vertex x y z, edge vertex1 vertex2 int),
// in the same set.
std::string crossings_path(const std::string& path);  // "out.ply" -> "out_crossings.ply"
void write_ply(const Surface& s, const std::string& path, OutputSet* set = nullptr, const SectionLabels& labels = {},
               const Polylines* lines = nullptr);
// Wavefront OBJ with vertex normals and the angle as a texture coordinate (v, vn, vt u 0.5 with
// u = angle / pi, f a/a/a b/b/b c/c/c); with lines, a group self_intersections of l a b, and
// a vn and vt for every curve point too (zero, 0 0.5), so that every v has both.
void write_obj(const Surface& s, const std::string& path, OutputSet* set = nullptr, const SectionLabels& labels = {},
               const Polylines* lines = nullptr);
// VTK XML PolyData: point arrays Normals (3), angle (1), rgb (3 x UInt8), self_intersection
// (UInt8, 1 on the curves' points); triangles as Polys, curve segments as Lines. With compress
// (the default) the appended arrays are zlib-compressed as ParaView saves them
// (files/vtk_xml.h); without, raw.
void write_vtp(const Surface& s, const std::string& path, OutputSet* set = nullptr, const SectionLabels& labels = {},
               const Polylines* lines = nullptr, bool compress = true);
// The colour of self-intersection curves in files, 0xAABBGGRR: white, as in the pictures.
inline constexpr std::uint32_t kCrossingRgba = 0xFFFFFFFFu;

// The double-point surface of a self-check (points in R^4, triangles): VTP with x, y, z as the
// points and w as a point array "w"; PLY with x y z w per vertex; OBJ with x y z (w in a
// comment line per vertex, "# w"). By extension, as write_surface.
void write_double_points(const std::vector<glm::vec4>& points, const std::vector<std::uint32_t>& triangles,
                         const std::string& path, OutputSet* set = nullptr, const SectionLabels& labels = {},
                         bool compress = true);
// A ParaView collection (.pvd) of a sweep's VTP files: one DataSet per file with its time
// value (the offset, or the isovalue), file names relative to the collection's folder, so
// ParaView's time axis is the sweep's parameter rather than the file index.
struct TimeStep {
  double time = 0.0;
  std::string file;  // relative to the .pvd
};
void write_pvd(const std::vector<TimeStep>& steps, const std::string& path, OutputSet* set = nullptr);

// A ParaView parallel PolyData file (.pvtp) over pieces that write_vtp wrote (with curves
// where `crossings`): the point arrays as write_vtp writes them, and each piece by its file name
// relative to the .pvtp's folder (vtkXMLPPolyDataReader reads them as one dataset).
void write_pvtp(const std::vector<std::string>& pieces, bool crossings, const std::string& path,
                OutputSet* set = nullptr);
// The file of piece k of a .pvtp: beside it, its stem with _k, as .vtp ("out.pvtp" ->
// "out_0.vtp", as ParaView names pieces).
std::string pvtp_piece_path(const std::string& pvtp, int piece);

// By extension: .ply, .obj or .vtp; throws std::invalid_argument for anything else.
void write_surface(const Surface& s, const std::string& path, OutputSet* set = nullptr,
                   const SectionLabels& labels = {}, const Polylines* lines = nullptr, bool compress = true);
// The checks write_surface makes of the extension and of the target (check_output_path),
// without writing. Throws std::invalid_argument or FileError.
void check_surface_path(const std::string& path);
// The same checks for write_double_points.
inline void check_double_points_path(const std::string& path) { check_surface_path(path); }

}  // namespace hs
