#include "io/surface_writers.h"

#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "files/atomic_file.h"
#include "files/vtk_xml.h"

namespace hs {

namespace {

template <class T>
void put(std::ostream& f, const T& v) {
  f.write(reinterpret_cast<const char*>(&v), sizeof v);
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string one_line(const std::string& s) {
  std::string out = s;
  for (char& ch : out)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7F) ch = '?';
  return out;
}

// "name value" lines for the text formats' comments.
std::vector<std::string> label_lines(const SectionLabels& labels) {
  std::vector<std::string> lines;
  for (const auto& [name, value] : labels.texts) lines.push_back(one_line(name) + " " + one_line(value));
  for (const auto& [name, value] : labels.numbers) {
    std::ostringstream v;
    v.precision(9);
    v << value;
    lines.push_back(one_line(name) + " " + v.str());
  }
  for (const auto& [name, x] : labels.vectors) {
    std::ostringstream v;
    v.precision(9);
    v << x.x << ',' << x.y << ',' << x.z << ',' << x.w;
    lines.push_back(one_line(name) + " " + v.str());
  }
  return lines;
}

// The piece's header attributes for V points, E line segments and F triangles.
std::string polydata_counts(std::size_t V, std::size_t E, std::size_t F) {
  return "NumberOfPoints=\"" + std::to_string(V) + "\" NumberOfVerts=\"0\" NumberOfLines=\"" + std::to_string(E) +
         "\" NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(F) + "\"";
}

// Points (xyz, three per point), then the segments as Lines (two point ids each; none: no
// Lines element) and the triangles as Polys, then the file.
void put_cells_and_write(VtkXmlWriter& w, const std::vector<float>& xyz, const std::vector<std::int64_t>& segments,
                         const std::vector<std::uint32_t>& triangles, const std::string& path, OutputSet* set) {
  w.open("Points");
  w.array("Float32", "Points", 3, xyz.data(), 4 * xyz.size());
  w.close("Points");
  const std::size_t E = segments.size() / 2, F = triangles.size() / 3;
  // Every array must live until w.write (VtkXmlWriter keeps pointers).
  std::vector<std::int64_t> line_offsets(E);
  for (std::size_t e = 0; e < E; ++e) line_offsets[e] = static_cast<std::int64_t>(2 * (e + 1));
  if (E > 0) {
    w.open("Lines");
    w.array("Int64", "connectivity", 1, segments.data(), 8 * segments.size());
    w.array("Int64", "offsets", 1, line_offsets.data(), 8 * E);
    w.close("Lines");
  }
  std::vector<std::int64_t> offsets(F), conn(triangles.begin(), triangles.end());
  for (std::size_t t = 0; t < F; ++t) offsets[t] = static_cast<std::int64_t>(3 * (t + 1));
  w.open("Polys");
  w.array("Int64", "connectivity", 1, conn.data(), 8 * conn.size());
  w.array("Int64", "offsets", 1, offsets.data(), 8 * F);
  w.close("Polys");
  w.write(path, set);
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    if (ch == '&') out += "&amp;";
    else if (ch == '"') out += "&quot;";
    else if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else out += ch;
  }
  return out;
}

}  // namespace

std::string crossings_path(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + "_crossings";
  return path.substr(0, dot) + "_crossings" + path.substr(dot);
}

void write_ply(const Surface& s, const std::string& path, OutputSet* set, const SectionLabels& labels,
               const Polylines* lines) {
  write_output(path, [&](std::ostream& f) {
    f << "ply\nformat binary_little_endian 1.0\ncomment hyperslice cross-section\n";
    for (const auto& line : label_lines(labels)) f << "comment " << line << "\n";
    f
      << "element vertex " << s.num_vertices() << "\n"
      << "property float x\nproperty float y\nproperty float z\n"
      << "property float nx\nproperty float ny\nproperty float nz\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float angle\n"
      // The angle again as a texture coordinate u = angle / pi (v = 0.5), under both names the
      // readers know: VTK's PLY reader keeps u v (as TCoords), Blender's only s t (as a UV
      // map), MeshLab's s t; each drops the properties it does not know.
      << "property float u\nproperty float v\nproperty float s\nproperty float t\n"
      << "element face " << s.num_triangles() << "\nproperty list uchar uint vertex_indices\n";
    f << "end_header\n";
    std::vector<char> buf;
    buf.reserve(s.num_vertices() * 47);
    for (std::size_t v = 0; v < s.num_vertices(); ++v) {
      const float xyz[7] = {s.position[v].x, s.position[v].y, s.position[v].z,
                            s.normal[v].x,   s.normal[v].y,   s.normal[v].z, s.normal[v].w};
      const char* p = reinterpret_cast<const char*>(xyz);
      buf.insert(buf.end(), p, p + 24);
      const std::uint32_t c = s.rgba[v];
      const unsigned char rgb[3] = {static_cast<unsigned char>(c & 0xFF), static_cast<unsigned char>((c >> 8) & 0xFF),
                                    static_cast<unsigned char>((c >> 16) & 0xFF)};
      buf.insert(buf.end(), rgb, rgb + 3);
      buf.insert(buf.end(), p + 24, p + 28);
      const float uv[4] = {s.normal[v].w / 3.14159265f, 0.5f, s.normal[v].w / 3.14159265f, 0.5f};
      const char* q = reinterpret_cast<const char*>(uv);
      buf.insert(buf.end(), q, q + 16);
    }
    f.write(buf.data(), static_cast<std::streamsize>(buf.size()));
    for (std::size_t t = 0; t < s.num_triangles(); ++t) {
      put(f, static_cast<unsigned char>(3));
      f.write(reinterpret_cast<const char*>(&s.triangles[3 * t]), 12);
    }
  }, set);
  if (!lines || lines->empty()) return;
  // The curves in a file of their own: joined to the surface's vertices, an edge element made
  // meshio refuse the file and MeshLab count the curve points into the surface's genus.
  write_output(crossings_path(path), [&](std::ostream& f) {
    f << "ply\nformat binary_little_endian 1.0\ncomment hyperslice self-intersection curves of a cross-section\n";
    for (const auto& line : label_lines(labels)) f << "comment " << line << "\n";
    f << "element vertex " << lines->points.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element edge " << lines->num_segments() << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
    for (const glm::vec4& p : lines->points) {
      const float xyz[3] = {p.x, p.y, p.z};
      f.write(reinterpret_cast<const char*>(xyz), 12);
    }
    for (std::size_t e = 0; e < lines->num_segments(); ++e)
      for (int i = 0; i < 2; ++i) put(f, static_cast<std::int32_t>(lines->segments[2 * e + i]));
  }, set);
}

void write_obj(const Surface& s, const std::string& path, OutputSet* set, const SectionLabels& labels,
               const Polylines* lines) {
  write_output(path, [&](std::ostream& f) {
    f << "# hyperslice cross-section: " << s.num_vertices() << " vertices, " << s.num_triangles() << " triangles\n";
    for (const auto& line : label_lines(labels)) f << "# " << line << "\n";
    f.precision(9);
    for (const auto& p : s.position) f << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    if (lines)
      for (const auto& p : lines->points) f << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const auto& n : s.normal) f << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
    // The orientation angle as a texture coordinate, u = angle / pi, as in the PLY.
    for (const auto& n : s.normal) f << "vt " << n.w / 3.14159265f << " 0.5\n";
    // The curve points have a normal and a texture coordinate too (zero, and 0 0.5), so that
    // every v has its vn and vt: readers that pair them by index (meshio) take the file.
    if (lines)
      for (std::size_t k = 0; k < lines->points.size(); ++k) f << "vn 0 0 0\nvt 0 0.5\n";
    for (std::size_t t = 0; t < s.num_triangles(); ++t) {
      f << 'f';
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t v = s.triangles[3 * t + i] + 1;
        f << ' ' << v << '/' << v << '/' << v;
      }
      f << '\n';
    }
    if (lines && !lines->empty()) {
      f << "g self_intersections\n";
      for (std::size_t e = 0; e < lines->num_segments(); ++e)
        f << "l " << s.num_vertices() + lines->segments[2 * e] + 1 << ' ' << s.num_vertices() + lines->segments[2 * e + 1] + 1
          << '\n';
    }
  }, set);
}

void write_vtp(const Surface& s, const std::string& path, OutputSet* set, const SectionLabels& labels,
               const Polylines* lines, bool compress) {
  const std::size_t S = s.num_vertices(), F = s.num_triangles();
  const std::size_t L = lines ? lines->points.size() : 0, E = lines ? lines->num_segments() : 0;
  const std::size_t V = S + L;
  std::vector<float> xyz(3 * V, 0.0f), nrm(3 * V, 0.0f), angle(V, 0.0f);
  std::vector<std::uint8_t> rgb(3 * V), crossing(V, 0);
  for (std::size_t v = 0; v < S; ++v) {
    for (int k = 0; k < 3; ++k) {
      xyz[3 * v + k] = s.position[v][k];
      nrm[3 * v + k] = s.normal[v][k];
      rgb[3 * v + k] = static_cast<std::uint8_t>((s.rgba[v] >> (8 * k)) & 0xFF);
    }
    angle[v] = s.normal[v].w;
  }
  for (std::size_t k = 0; k < L; ++k) {
    for (int i = 0; i < 3; ++i) {
      xyz[3 * (S + k) + i] = lines->points[k][i];
      rgb[3 * (S + k) + i] = static_cast<std::uint8_t>((kCrossingRgba >> (8 * i)) & 0xFF);
    }
    crossing[S + k] = 1;
  }
  std::vector<std::int64_t> segments(2 * E);
  for (std::size_t e = 0; e < 2 * E; ++e) segments[e] = static_cast<std::int64_t>(S + lines->segments[e]);
  VtkXmlWriter w("PolyData", polydata_counts(V, E, F), compress);
  for (const auto& [name, value] : labels.texts) w.field_string(name, value);
  for (const auto& [name, value] : labels.numbers) w.field_number(name, value);
  for (const auto& [name, value] : labels.vectors) w.field_vector(name, value);
  w.open("PointData", "Normals=\"Normals\"");
  w.array("Float32", "Normals", 3, nrm.data(), 12 * V);
  w.array("Float32", "angle", 1, angle.data(), 4 * V);
  w.array("UInt8", "rgb", 3, rgb.data(), 3 * V);
  if (L > 0) w.array("UInt8", "self_intersection", 1, crossing.data(), V);
  w.close("PointData");
  put_cells_and_write(w, xyz, segments, s.triangles, path, set);
}

void write_pvd(const std::vector<TimeStep>& steps, const std::string& path, OutputSet* set) {
  const FileWriter write = [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    out.precision(17);  // the offsets as the field data has them, to the last bit
    for (const TimeStep& t : steps)
      out << "    <DataSet timestep=\"" << t.time << "\" group=\"\" part=\"0\" file=\"" << xml_escaped(t.file) << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
  };
  if (set) set->add(path, write);
  else write_file_atomically(path, write);
}

void write_pvtp(const std::vector<std::string>& pieces, bool crossings, const std::string& path, OutputSet* set) {
  const FileWriter write = [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n"
        << "  <PPolyData GhostLevel=\"0\">\n"
        << "    <PPointData Normals=\"Normals\">\n"
        << "      <PDataArray type=\"Float32\" Name=\"Normals\" NumberOfComponents=\"3\"/>\n"
        << "      <PDataArray type=\"Float32\" Name=\"angle\" NumberOfComponents=\"1\"/>\n"
        << "      <PDataArray type=\"UInt8\" Name=\"rgb\" NumberOfComponents=\"3\"/>\n";
    if (crossings) out << "      <PDataArray type=\"UInt8\" Name=\"self_intersection\" NumberOfComponents=\"1\"/>\n";
    out << "    </PPointData>\n"
        << "    <PPoints>\n      <PDataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
    for (const std::string& piece : pieces) out << "    <Piece Source=\"" << xml_escaped(piece) << "\"/>\n";
    out << "  </PPolyData>\n</VTKFile>\n";
  };
  if (set) set->add(path, write);
  else write_file_atomically(path, write);
}

std::string pvtp_piece_path(const std::string& pvtp, int piece) {
  const std::string stem = ends_with(pvtp, ".pvtp") ? pvtp.substr(0, pvtp.size() - 5) : pvtp;
  return stem + "_" + std::to_string(piece) + ".vtp";
}

void check_surface_path(const std::string& path) {
  if (!ends_with(path, ".ply") && !ends_with(path, ".obj") && !ends_with(path, ".vtp"))
    throw std::invalid_argument("-o " + path + ": the output must end in .ply, .obj or .vtp");
  check_output_path(path);
}

void write_surface(const Surface& s, const std::string& path, OutputSet* set, const SectionLabels& labels,
                   const Polylines* lines, bool compress) {
  if (ends_with(path, ".ply")) return write_ply(s, path, set, labels, lines);
  if (ends_with(path, ".obj")) return write_obj(s, path, set, labels, lines);
  if (ends_with(path, ".vtp")) return write_vtp(s, path, set, labels, lines, compress);
  throw std::invalid_argument("-o " + path + ": the output must end in .ply, .obj or .vtp");
}

void write_double_points(const std::vector<glm::vec4>& points, const std::vector<std::uint32_t>& triangles,
                         const std::string& path, OutputSet* set, const SectionLabels& labels, bool compress) {
  const std::size_t V = points.size(), F = triangles.size() / 3;
  if (ends_with(path, ".vtp")) {
    std::vector<float> xyz(3 * V), w4(V);
    for (std::size_t v = 0; v < V; ++v) {
      for (int k = 0; k < 3; ++k) xyz[3 * v + k] = points[v][k];
      w4[v] = points[v].w;
    }
    VtkXmlWriter w("PolyData", polydata_counts(V, 0, F), compress);
    for (const auto& [name, value] : labels.texts) w.field_string(name, value);
    for (const auto& [name, value] : labels.numbers) w.field_number(name, value);
    w.open("PointData", "Scalars=\"w\"");
    w.array("Float32", "w", 1, w4.data(), 4 * V);
    w.close("PointData");
    put_cells_and_write(w, xyz, {}, triangles, path, set);
    return;
  }
  if (ends_with(path, ".ply")) {
    write_output(path, [&](std::ostream& f) {
      f << "ply\nformat binary_little_endian 1.0\ncomment hyperslice double points in R^4\n";
      for (const auto& line : label_lines(labels)) f << "comment " << line << "\n";
      f << "element vertex " << V << "\nproperty float x\nproperty float y\nproperty float z\nproperty float w\n"
        << "element face " << F << "\nproperty list uchar uint vertex_indices\nend_header\n";
      for (const glm::vec4& p : points) {
        const float x[4] = {p.x, p.y, p.z, p.w};
        f.write(reinterpret_cast<const char*>(x), 16);
      }
      for (std::size_t t = 0; t < F; ++t) {
        put(f, static_cast<unsigned char>(3));
        f.write(reinterpret_cast<const char*>(&triangles[3 * t]), 12);
      }
    }, set);
    return;
  }
  if (ends_with(path, ".obj")) {
    write_output(path, [&](std::ostream& f) {
      f << "# hyperslice double points in R^4: " << V << " vertices, " << F << " triangles; x y z per v, w in the line after\n";
      for (const auto& line : label_lines(labels)) f << "# " << line << "\n";
      f.precision(9);
      for (const glm::vec4& p : points) f << "v " << p.x << ' ' << p.y << ' ' << p.z << "\n# w " << p.w << '\n';
      for (std::size_t t = 0; t < F; ++t)
        f << "f " << triangles[3 * t] + 1 << ' ' << triangles[3 * t + 1] + 1 << ' ' << triangles[3 * t + 2] + 1 << '\n';
    }, set);
    return;
  }
  throw std::invalid_argument("-o " + path + ": the output must end in .ply, .obj or .vtp");
}

}  // namespace hs
