#include "io/surface_writers.h"

#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "complex/atomic_file.h"
#include "complex/vtk_xml.h"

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
  return lines;
}

}  // namespace

void write_ply(const Surface& s, const std::string& path, OutputSet* set, const SectionLabels& labels) {
  write_output(path, [&](std::ostream& f) {
    f << "ply\nformat binary_little_endian 1.0\ncomment hyperslice cross-section\n";
    for (const auto& line : label_lines(labels)) f << "comment " << line << "\n";
    f
      << "element vertex " << s.num_vertices() << "\n"
      << "property float x\nproperty float y\nproperty float z\n"
      << "property float nx\nproperty float ny\nproperty float nz\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float angle\n"
      // The angle again as a texture coordinate u = angle / pi (v = 0.5): VTK's and Blender's
      // PLY readers drop unknown properties but keep u and v (as TCoords, as a UV map).
      << "property float u\nproperty float v\n"
      << "element face " << s.num_triangles() << "\nproperty list uchar uint vertex_indices\nend_header\n";
    std::vector<char> buf;
    buf.reserve(s.num_vertices() * 39);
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
      const float uv[2] = {s.normal[v].w / 3.14159265f, 0.5f};
      const char* q = reinterpret_cast<const char*>(uv);
      buf.insert(buf.end(), q, q + 8);
    }
    f.write(buf.data(), static_cast<std::streamsize>(buf.size()));
    for (std::size_t t = 0; t < s.num_triangles(); ++t) {
      put(f, static_cast<unsigned char>(3));
      f.write(reinterpret_cast<const char*>(&s.triangles[3 * t]), 12);
    }
  }, set);
}

void write_obj(const Surface& s, const std::string& path, OutputSet* set, const SectionLabels& labels) {
  write_output(path, [&](std::ostream& f) {
    f << "# hyperslice cross-section: " << s.num_vertices() << " vertices, " << s.num_triangles() << " triangles\n";
    for (const auto& line : label_lines(labels)) f << "# " << line << "\n";
    f.precision(9);
    for (const auto& p : s.position) f << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (const auto& n : s.normal) f << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
    // The orientation angle as a texture coordinate, u = angle / pi, as in the PLY.
    for (const auto& n : s.normal) f << "vt " << n.w / 3.14159265f << " 0.5\n";
    for (std::size_t t = 0; t < s.num_triangles(); ++t) {
      f << 'f';
      for (int i = 0; i < 3; ++i) {
        const std::uint32_t v = s.triangles[3 * t + i] + 1;
        f << ' ' << v << '/' << v << '/' << v;
      }
      f << '\n';
    }
  }, set);
}

void write_vtp(const Surface& s, const std::string& path, OutputSet* set, const SectionLabels& labels) {
  const std::size_t V = s.num_vertices(), F = s.num_triangles();
  std::vector<float> xyz(3 * V), nrm(3 * V), angle(V);
  std::vector<std::uint8_t> rgb(3 * V);
  for (std::size_t v = 0; v < V; ++v) {
    for (int k = 0; k < 3; ++k) {
      xyz[3 * v + k] = s.position[v][k];
      nrm[3 * v + k] = s.normal[v][k];
      rgb[3 * v + k] = static_cast<std::uint8_t>((s.rgba[v] >> (8 * k)) & 0xFF);
    }
    angle[v] = s.normal[v].w;
  }
  std::vector<std::int64_t> offsets(F);
  for (std::size_t t = 0; t < F; ++t) offsets[t] = static_cast<std::int64_t>(3 * (t + 1));
  std::vector<std::int64_t> conn(s.triangles.begin(), s.triangles.end());
  VtkXmlWriter w("PolyData", "NumberOfPoints=\"" + std::to_string(V) +
                                 "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
                                 std::to_string(F) + "\"");
  for (const auto& [name, value] : labels.texts) w.field_string(name, value);
  for (const auto& [name, value] : labels.numbers) w.field_number(name, value);
  w.open("PointData", "Normals=\"Normals\"");
  w.array("Float32", "Normals", 3, nrm.data(), 12 * V);
  w.array("Float32", "angle", 1, angle.data(), 4 * V);
  w.array("UInt8", "rgb", 3, rgb.data(), 3 * V);
  w.close("PointData");
  w.open("Points");
  w.array("Float32", "Points", 3, xyz.data(), 12 * V);
  w.close("Points");
  w.open("Polys");
  w.array("Int64", "connectivity", 1, conn.data(), 8 * conn.size());
  w.array("Int64", "offsets", 1, offsets.data(), 8 * F);
  w.close("Polys");
  w.write(path, set);
}

void write_pvd(const std::vector<TimeStep>& steps, const std::string& path, OutputSet* set) {
  const FileWriter write = [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    out.precision(9);
    for (const TimeStep& t : steps) {
      std::string file;  // XML-escaped
      for (const char ch : t.file) {
        if (ch == '&') file += "&amp;";
        else if (ch == '"') file += "&quot;";
        else if (ch == '<') file += "&lt;";
        else if (ch == '>') file += "&gt;";
        else file += ch;
      }
      out << "    <DataSet timestep=\"" << t.time << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
  };
  if (set) set->add(path, write);
  else write_file_atomically(path, write);
}

void check_surface_path(const std::string& path) {
  if (!ends_with(path, ".ply") && !ends_with(path, ".obj") && !ends_with(path, ".vtp"))
    throw std::invalid_argument("-o " + path + ": the output must end in .ply, .obj or .vtp");
  check_output_path(path);
}

void write_surface(const Surface& s, const std::string& path, OutputSet* set, const SectionLabels& labels) {
  if (ends_with(path, ".ply")) return write_ply(s, path, set, labels);
  if (ends_with(path, ".obj")) return write_obj(s, path, set, labels);
  if (ends_with(path, ".vtp")) return write_vtp(s, path, set, labels);
  throw std::invalid_argument("-o " + path + ": the output must end in .ply, .obj or .vtp");
}

}  // namespace hs
