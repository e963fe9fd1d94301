#include "import/gmsh_part.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <unistd.h>

#include "complex/atomic_file.h"

#ifdef HS_WITH_GMSH
#include "import/gmsh_array.h"
#include "import/gmsh_library.h"
#endif

namespace hs {

double gmsh_part_temperature(double x, double y, double z) {
  return 20.0 + 60.0 * std::exp(-((x + 0.45) * (x + 0.45) + y * y + z * z) / 0.1) + 10.0 * z;
}

void make_gmsh_part(const std::string& path, const GmshPartOptions& o) {
  if (!(o.size >= 0.005 && o.size <= 1.0)) throw std::invalid_argument("--size must be 0.005..1, got " + std::to_string(o.size));
  if (o.msh_version != 2 && o.msh_version != 4)
    throw std::invalid_argument("--msh-version must be 2 or 4, got " + std::to_string(o.msh_version));
  check_output_path(path);
#ifndef HS_WITH_GMSH
  throw std::runtime_error("this hyperslice was built without Gmsh: rebuild with -DHS_WITH_GMSH=ON (Debian libgmsh-dev)");
#else
  // Gmsh writes files itself: into a private folder, then copied into place by our rules.
  char dir_template[] = "/tmp/hyperslice-gmsh-XXXXXX";
  const char* dir = ::mkdtemp(dir_template);
  if (!dir) throw std::runtime_error("cannot make a temporary folder for Gmsh");
  const std::string scratch = std::string(dir) + "/part.msh";
  struct Cleanup {
    std::string file, folder;
    ~Cleanup() {
      std::remove(file.c_str());
      ::rmdir(folder.c_str());
    }
  } cleanup{scratch, dir};
  {
    detail::GmshSession session;
    detail::GmshLibrary& g = session.gmsh;
    g.call(g.gmshModelAdd, "part");
    const int box = g.call(g.gmshModelOccAddBox, -1.0, -1.0, -0.5, 2.0, 2.0, 1.0, -1);
    const int hole = g.call(g.gmshModelOccAddCylinder, 0.35, 0.0, -0.5, 0.0, 0.0, 1.0, 0.3, -1, 2 * M_PI);
    int object[2] = {3, box}, tool[2] = {3, hole};
    int* out = nullptr;
    std::size_t out_n = 0;
    int** map = nullptr;
    std::size_t* map_n = nullptr;
    std::size_t map_nn = 0;
    g.call(g.gmshModelOccCut, object, std::size_t(2), tool, std::size_t(2), &out, &out_n, &map, &map_n, &map_nn, -1, 1, 1);
    g.gmshFree(out);
    for (std::size_t k = 0; k < map_nn; ++k) g.gmshFree(map[k]);
    g.gmshFree(map);
    g.gmshFree(map_n);
    g.call(g.gmshModelOccSynchronize);
    g.call(g.gmshOptionSetNumber, "Mesh.MeshSizeMax", o.size);
    g.call(g.gmshOptionSetNumber, "Mesh.MeshSizeMin", o.size / 4);
    g.call(g.gmshOptionSetNumber, "General.NumThreads", 1.0);
    g.call(g.gmshModelMeshGenerate, 3);
    detail::GmshArray<std::size_t> tags(g);
    detail::GmshArray<double> coord(g), parametric(g);
    g.call(g.gmshModelMeshGetNodes, &tags.data, &tags.size, &coord.data, &coord.size, &parametric.data, &parametric.size,
           -1, -1, 0, 0);
    std::vector<std::size_t> node_tags(tags.begin(), tags.end());
    std::vector<double> values(tags.size);
    for (std::size_t i = 0; i < tags.size; ++i)
      values[i] = gmsh_part_temperature(coord[3 * i], coord[3 * i + 1], coord[3 * i + 2]);
    g.call(g.gmshOptionSetNumber, "Mesh.MshFileVersion", o.msh_version == 2 ? 2.2 : 4.1);
    g.call(g.gmshOptionSetNumber, "Mesh.Binary", o.binary ? 1.0 : 0.0);
    g.call(g.gmshWrite, scratch.c_str());
    g.call(g.gmshOptionSetNumber, "PostProcessing.SaveMesh", 0.0);  // the view appends its data only
    const int view = g.call(g.gmshViewAdd, "temperature", -1);
    g.call(g.gmshViewAddHomogeneousModelData, view, 0, "", "NodeData", node_tags.data(), node_tags.size(), values.data(),
           values.size(), 0.0, 1, 0);
    g.call(g.gmshViewWrite, view, scratch.c_str(), 1);
  }
  std::ifstream in(scratch, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throw std::runtime_error("Gmsh wrote no mesh");
  write_file_atomically(path, [&](std::ostream& f) { f.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
#endif
}

}  // namespace hs
