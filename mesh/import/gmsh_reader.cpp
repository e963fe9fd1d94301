// Gmsh's SDK for .msh files, versions 2 and 4, ASCII and binary (built with -DHS_WITH_GMSH=ON;
// the library is loaded at run time, import/gmsh_library.h says why).
#include "import/tet_mesh.h"

#include "complex/atomic_file.h"

#ifndef HS_WITH_GMSH

namespace hs {
bool built_with_gmsh() { return false; }
TetMesh read_gmsh_mesh(const std::string& path) {
  throw FileError(path, "this hyperslice was built without Gmsh: rebuild with -DHS_WITH_GMSH=ON (Debian libgmsh-dev) to read .msh");
}
}  // namespace hs

#else

#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "import/gmsh_array.h"
#include "import/gmsh_library.h"

namespace hs {

namespace {

constexpr int kGmshTet4 = 4;

}  // namespace

bool built_with_gmsh() { return true; }

TetMesh read_gmsh_mesh(const std::string& path) {
  TetMesh m;
  m.file = path;
  m.format = "Gmsh .msh";
  try {
    detail::GmshSession session;
    detail::GmshLibrary& g = session.gmsh;
    g.call(g.gmshOpen, path.c_str());
    detail::GmshArray<std::size_t> node_tags(g);
    detail::GmshArray<double> coord(g), parametric(g);
    g.call(g.gmshModelMeshGetNodes, &node_tags.data, &node_tags.size, &coord.data, &coord.size, &parametric.data,
           &parametric.size, -1, -1, 0, 0);
    // Node tags need not be contiguous: a dense map where they nearly are, a hash otherwise.
    std::size_t max_tag = 0;
    for (std::size_t t : node_tags) max_tag = std::max(max_tag, t);
    const bool dense = max_tag <= 4 * node_tags.size + 1024;
    std::vector<std::int64_t> dense_index(dense ? max_tag + 1 : 0, -1);
    std::unordered_map<std::size_t, std::int64_t> sparse_index;
    m.points.resize(node_tags.size);
    for (std::size_t i = 0; i < node_tags.size; ++i) {
      m.points[i] = {coord[3 * i], coord[3 * i + 1], coord[3 * i + 2]};
      if (dense) dense_index[node_tags[i]] = static_cast<std::int64_t>(i);
      else sparse_index[node_tags[i]] = static_cast<std::int64_t>(i);
    }
    auto index_of = [&](std::size_t tag) -> std::int64_t {
      if (dense) return tag < dense_index.size() ? dense_index[tag] : -1;
      const auto it = sparse_index.find(tag);
      return it == sparse_index.end() ? -1 : it->second;
    };
    detail::GmshArray<int> types(g);
    g.call(g.gmshModelMeshGetElementTypes, &types.data, &types.size, -1, -1);
    for (int type : types) {
      detail::GmshArray<std::size_t> element_tags(g), element_nodes(g);
      g.call(g.gmshModelMeshGetElementsByType, type, &element_tags.data, &element_tags.size, &element_nodes.data,
             &element_nodes.size, -1, std::size_t(0), std::size_t(1));
      if (type == kGmshTet4) {
        m.tets.reserve(m.tets.size() + element_nodes.size);
        for (std::size_t k = 0; k < element_nodes.size; ++k) {
          const std::int64_t i = index_of(element_nodes[k]);
          if (i < 0)
            throw FileError(path, "element " + std::to_string(element_tags[k / 4]) + ": node " +
                                      std::to_string(element_nodes[k]) + " does not exist");
          m.tets.push_back(i);
        }
        for (std::size_t e : element_tags) m.cell_ids.push_back(static_cast<std::int64_t>(e));
        continue;
      }
      char* name = nullptr;
      int dim = 0, order = 0, nodes = 0, primary = 0;
      detail::GmshArray<double> local(g);
      g.call(g.gmshModelMeshGetElementProperties, type, &name, &dim, &order, &nodes, &local.data, &local.size, &primary);
      (dim == 3 ? m.skipped_solids : m.ignored_lower_dim)[g.take(name)] += static_cast<std::int64_t>(element_tags.size);
    }
    // $NodeData blocks become views; the first step of each is a point array.
    detail::GmshArray<int> views(g);
    g.call(g.gmshViewGetTags, &views.data, &views.size);
    for (int tag : views) {
      const int index = g.call(g.gmshViewGetIndex, tag);
      char* name = nullptr;
      g.call(g.gmshOptionGetString, ("View[" + std::to_string(index) + "].Name").c_str(), &name);
      PointArray a;
      a.name = g.take(name);
      char* data_type = nullptr;
      detail::GmshArray<std::size_t> tags(g);
      detail::GmshArray<double> data(g);
      double time = 0;
      int components = 0;
      g.call(g.gmshViewGetHomogeneousModelData, tag, 0, &data_type, &tags.data, &tags.size, &data.data, &data.size,
             &time, &components);
      if (g.take(data_type) != "NodeData" || components < 1) continue;
      a.components = components;
      a.values.assign(m.points.size() * components, std::numeric_limits<double>::quiet_NaN());
      for (std::size_t k = 0; k < tags.size; ++k) {
        const std::int64_t i = index_of(tags[k]);
        if (i < 0) throw FileError(path, "$NodeData '" + a.name + "': node " + std::to_string(tags[k]) + " does not exist");
        for (int c = 0; c < components; ++c) a.values[i * components + c] = data[k * components + c];
      }
      m.arrays.push_back(std::move(a));
    }
  } catch (const FileError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw FileError(path, e.what());
  }
  return m;
}

}  // namespace hs

#endif
