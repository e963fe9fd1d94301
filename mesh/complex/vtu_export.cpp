#include "complex/vtu_export.h"

#include <cstdint>
#include <vector>

#include "complex/vtk_xml.h"

namespace hs {

void write_vtu(const TetComplex& c, const std::string& path, OutputSet* set) {
  const std::uint64_t V = static_cast<std::uint64_t>(c.num_vertices()), T = static_cast<std::uint64_t>(c.num_tets());
  std::vector<float> xyz(3 * V);
  for (std::uint64_t v = 0; v < V; ++v)
    for (int k = 0; k < 3; ++k) xyz[3 * v + k] = c.position[v][k];
  std::vector<std::int64_t> offsets(T);
  for (std::uint64_t t = 0; t < T; ++t) offsets[t] = static_cast<std::int64_t>(4 * (t + 1));
  std::vector<std::uint8_t> types(T, 10);  // VTK_TETRA
  std::vector<std::int32_t> ids(T);
  for (std::uint64_t t = 0; t < T; ++t) ids[t] = static_cast<std::int32_t>(t);

  VtkXmlWriter w("UnstructuredGrid", "NumberOfPoints=\"" + std::to_string(V) + "\" NumberOfCells=\"" +
                                         std::to_string(T) + "\"");
  w.open("PointData");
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
