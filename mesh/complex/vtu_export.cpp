#include "complex/vtu_export.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "files/vtk_xml.h"

namespace hs {

VtuProjection parse_vtu_projection(const std::string& name) {
  for (VtuProjection p : {VtuProjection::Xyz, VtuProjection::Xyw, VtuProjection::Xzw, VtuProjection::Yzw,
                          VtuProjection::Stereographic})
    if (name == vtu_projection_name(p)) return p;
  throw std::invalid_argument("--vtu-projection " + name + ": must be xyz, xyw, xzw, yzw or stereographic");
}

const char* vtu_projection_name(VtuProjection p) {
  switch (p) {
    case VtuProjection::Xyz: return "xyz";
    case VtuProjection::Xyw: return "xyw";
    case VtuProjection::Xzw: return "xzw";
    case VtuProjection::Yzw: return "yzw";
    case VtuProjection::Stereographic: return "stereographic";
  }
  return "xyz";
}

namespace {

std::vector<float> projected(const TetComplex& c, VtuProjection projection) {
  const std::size_t V = static_cast<std::size_t>(c.num_vertices());
  std::vector<float> xyz(3 * V);
  if (projection != VtuProjection::Stereographic) {
    const int axes[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
    const int* a = axes[static_cast<int>(projection)];
    for (std::size_t v = 0; v < V; ++v)
      for (int k = 0; k < 3; ++k) xyz[3 * v + k] = c.position[v][a[k]];
    return xyz;
  }
  // Stereographic from the top of the bounding sphere (centre the mean vertex, radius the
  // farthest vertex), in units of the radius.
  double centre[4] = {0, 0, 0, 0};
  for (const auto& x : c.position)
    for (int k = 0; k < 4; ++k) centre[k] += x[k];
  for (double& m : centre) m /= std::max<double>(1.0, double(V));
  double r = 0.0;
  for (const auto& x : c.position) {
    double d2 = 0.0;
    for (int k = 0; k < 4; ++k) d2 += (x[k] - centre[k]) * (x[k] - centre[k]);
    r = std::max(r, std::sqrt(d2));
  }
  if (!(r > 0.0)) r = 1.0;
  // An orthonormal basis of the pole's complement: Gram-Schmidt on the axes x, y, z.
  const double* u = kStereographicPole;
  double basis[3][4];
  for (int b = 0; b < 3; ++b) {
    double e[4] = {0, 0, 0, 0};
    e[b] = 1.0;
    const double eu = e[0] * u[0] + e[1] * u[1] + e[2] * u[2] + e[3] * u[3];
    for (int k = 0; k < 4; ++k) e[k] -= eu * u[k];
    for (int j = 0; j < b; ++j) {
      const double ej = e[0] * basis[j][0] + e[1] * basis[j][1] + e[2] * basis[j][2] + e[3] * basis[j][3];
      for (int k = 0; k < 4; ++k) e[k] -= ej * basis[j][k];
    }
    const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3]);
    for (int k = 0; k < 4; ++k) basis[b][k] = e[k] / n;
  }
  for (std::size_t v = 0; v < V; ++v) {
    double q[4];
    for (int k = 0; k < 4; ++k) q[k] = (c.position[v][k] - centre[k]) / r;
    const double qu = q[0] * u[0] + q[1] * u[1] + q[2] * u[2] + q[3] * u[3];
    const double denominator = std::max(1.0 - qu, 1e-6);  // at the pole: far, but finite
    for (int b = 0; b < 3; ++b) {
      const double coordinate = q[0] * basis[b][0] + q[1] * basis[b][1] + q[2] * basis[b][2] + q[3] * basis[b][3];
      xyz[3 * v + b] = static_cast<float>(coordinate / denominator);
    }
  }
  return xyz;
}

}  // namespace

void write_vtu(const TetComplex& c, const std::string& path, OutputSet* set, VtuProjection projection, bool compress) {
  const std::uint64_t V = static_cast<std::uint64_t>(c.num_vertices()), T = static_cast<std::uint64_t>(c.num_tets());
  const std::vector<float> xyz = projected(c, projection);
  std::vector<std::int64_t> offsets(T);
  for (std::uint64_t t = 0; t < T; ++t) offsets[t] = static_cast<std::int64_t>(4 * (t + 1));
  std::vector<std::uint8_t> types(T, 10);  // VTK_TETRA
  std::vector<std::int32_t> ids(T);
  for (std::uint64_t t = 0; t < T; ++t) ids[t] = static_cast<std::int32_t>(t);

  VtkXmlWriter w("UnstructuredGrid", "NumberOfPoints=\"" + std::to_string(V) + "\" NumberOfCells=\"" +
                                         std::to_string(T) + "\"",
                 compress);
  // Numbers only in the field data: meshio refuses a file with a string array in it.
  w.field_number("projection", static_cast<double>(projection));
  // w alone, so that ParaView's Contour runs on it without a Calculator; a field's graph also
  // carries the field by its name (F = w / K).
  std::vector<float> height(V), field(c.is_graph() ? V : 0);
  for (std::uint64_t v = 0; v < V; ++v) height[v] = c.position[v].w;
  for (std::uint64_t v = 0; v < field.size(); ++v) field[v] = static_cast<float>(double(c.position[v].w) / c.field_scale);
  w.open("PointData", "Scalars=\"w\"");
  w.array("Float32", "w", 1, height.data(), 4 * V);
  if (!field.empty()) {
    const bool taken = c.field_name == "w" || c.field_name == "R4" || c.field_name == "normal4" || c.field_name == "param";
    w.array("Float32", taken ? c.field_name + "_field" : c.field_name, 1, field.data(), 4 * V);
  }
  w.array("Float32", "R4", 4, c.position.data(), 16 * V);
  if (!c.normal4.empty()) w.array("Float32", "normal4", 4, c.normal4.data(), 16 * V);
  if (c.has_param()) w.array("Float32", "param", 3, c.param.data(), 12 * V);
  w.close("PointData");
  w.open("CellData");
  w.array("Int32", "tet", 1, ids.data(), 4 * T);
  w.close("CellData");
  w.open("Points");
  w.array("Float32", "", 3, xyz.data(), 12 * V);
  w.close("Points");
  w.open("Cells");
  w.array("Int32", "connectivity", 1, c.tet_vertices.data(), 16 * T);
  w.array("Int64", "offsets", 1, offsets.data(), 8 * T);
  w.array("UInt8", "types", 1, types.data(), T);
  w.close("Cells");
  w.write(path, set);
}

}  // namespace hs
