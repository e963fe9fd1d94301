// hyperslice-gmsh: Gmsh's SDK in a process of its own (internal to hyperslice_import).
//
// Why a process: libgmsh carries its own copies of TetGen and exports their symbols
// (tetgenmesh::...), which interpose on the TetGen hyperslice meshes with (a crash in
// tetgenmesh::makepoint, seen here); loading it with RTLD_DEEPBIND instead breaks Gmsh's
// std::regex (a bad_cast from copy-relocated locale ids, seen here). This program links Gmsh
// and nothing of TetGen; hyperslice runs it and reads its answer (import/gmsh_reader.cpp). It
// is confined as every reader is (import/helper_process.h, import/sandbox.h).
//
//   hyperslice-gmsh read MESH.msh OUT     the mesh in import/mesh_answer.h's layout (element
//                                         tags as cell ids, node data's first step as arrays)
//   hyperslice-gmsh part OUT.msh SIZE VERSION BINARY   make_gmsh_part's model, meshed
//
// Errors: one line on stderr, exit status 1.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include <gmsh.h>

#include "import/gmsh_part.h"
#include "import/mesh_answer.h"
#include "import/sandbox.h"

namespace {

void quiet() {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 0);
}

void read_mesh(const std::string& path, const std::string& out_path) {
  quiet();
  // hyperslice sends only files with an MSH header (import/gmsh_reader.cpp); should another
  // reach Gmsh's script parser, it can start no program.
  const std::string why = hs::detail::forbid_new_programs();
  if (!why.empty()) throw std::string("cannot confine Gmsh: " + why);
  gmsh::open(path);
  std::vector<std::size_t> node_tags;
  std::vector<double> coord, parametric;
  gmsh::model::mesh::getNodes(node_tags, coord, parametric, -1, -1, false, false);
  // Node tags need not be contiguous: a dense map where they nearly are, a hash otherwise.
  std::size_t max_tag = 0;
  for (std::size_t t : node_tags) max_tag = std::max(max_tag, t);
  const bool dense = max_tag <= 4 * node_tags.size() + 1024;
  std::vector<std::int64_t> dense_index(dense ? max_tag + 1 : 0, -1);
  std::unordered_map<std::size_t, std::int64_t> sparse_index;
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    if (dense) dense_index[node_tags[i]] = static_cast<std::int64_t>(i);
    else sparse_index[node_tags[i]] = static_cast<std::int64_t>(i);
  }
  auto index_of = [&](std::size_t tag) -> std::int64_t {
    if (dense) return tag < dense_index.size() ? dense_index[tag] : -1;
    const auto it = sparse_index.find(tag);
    return it == sparse_index.end() ? -1 : it->second;
  };
  std::vector<std::int64_t> tets, tags;
  std::map<std::pair<int, std::string>, std::int64_t> others;
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types);
  for (int type : types) {
    std::vector<std::size_t> element_tags, element_nodes;
    gmsh::model::mesh::getElementsByType(type, element_tags, element_nodes);
    if (type == 4) {  // the 4-node tetrahedron
      for (std::size_t k = 0; k < element_nodes.size(); ++k) {
        const std::int64_t i = index_of(element_nodes[k]);
        if (i < 0)
          throw std::string("element " + std::to_string(element_tags[k / 4]) + ": node " +
                            std::to_string(element_nodes[k]) + " does not exist");
        tets.push_back(i);
      }
      for (std::size_t e : element_tags) tags.push_back(static_cast<std::int64_t>(e));
      continue;
    }
    std::string name;
    int dim = 0, order = 0, nodes = 0, primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(type, name, dim, order, nodes, local, primary);
    others[{dim == 3 ? 1 : 0, name}] += static_cast<std::int64_t>(element_tags.size());
  }
  hs::TetMesh m;
  m.format = "Gmsh .msh";
  m.points.resize(node_tags.size());
  for (std::size_t i = 0; i < node_tags.size(); ++i) m.points[i] = {coord[3 * i], coord[3 * i + 1], coord[3 * i + 2]};
  m.tets = std::move(tets);
  m.cell_ids = std::move(tags);
  for (const auto& [key, n] : others) (key.first ? m.skipped_solids : m.ignored_lower_dim)[key.second] += n;
  // $NodeData blocks become views; the first step of each is a point array.
  std::vector<int> views;
  gmsh::view::getTags(views);
  for (int tag : views) {
    std::string name, data_type;
    gmsh::option::getString("View[" + std::to_string(gmsh::view::getIndex(tag)) + "].Name", name);
    std::vector<std::size_t> data_tags;
    std::vector<double> data;
    double time = 0;
    int components = 0;
    gmsh::view::getHomogeneousModelData(tag, 0, data_type, data_tags, data, time, components);
    if (data_type != "NodeData" || components < 1) continue;
    std::vector<double> values(node_tags.size() * components, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < data_tags.size(); ++k) {
      const std::int64_t i = index_of(data_tags[k]);
      if (i < 0) throw std::string("$NodeData '" + name + "': node " + std::to_string(data_tags[k]) + " does not exist");
      for (int c = 0; c < components; ++c) values[i * components + c] = data[k * components + c];
    }
    m.arrays.push_back({name, components, std::move(values)});
  }
  if (!hs::detail::write_mesh_answer(m, out_path)) throw std::string("cannot write the answer");
}

void make_part(const std::string& out, double size, int version, bool binary) {
  quiet();
  gmsh::model::add("part");
  const int box = gmsh::model::occ::addBox(-1, -1, -0.5, 2, 2, 1);
  const int hole = gmsh::model::occ::addCylinder(0.35, 0, -0.5, 0, 0, 1, 0.3);
  std::vector<std::pair<int, int>> result;
  std::vector<std::vector<std::pair<int, int>>> map;
  gmsh::model::occ::cut({{3, box}}, {{3, hole}}, result, map);
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMax", size);
  gmsh::option::setNumber("Mesh.MeshSizeMin", size / 4);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::model::mesh::generate(3);
  std::vector<std::size_t> tags;
  std::vector<double> coord, parametric;
  gmsh::model::mesh::getNodes(tags, coord, parametric, -1, -1, false, false);
  std::vector<std::vector<double>> values(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i)
    values[i] = {hs::gmsh_part_temperature(coord[3 * i], coord[3 * i + 1], coord[3 * i + 2])};
  gmsh::option::setNumber("Mesh.MshFileVersion", version == 2 ? 2.2 : 4.1);
  gmsh::option::setNumber("Mesh.Binary", binary ? 1 : 0);
  gmsh::write(out);
  gmsh::option::setNumber("PostProcessing.SaveMesh", 0);  // the view appends its data only
  const int view = gmsh::view::add("temperature");
  gmsh::view::addModelData(view, 0, "", "NodeData", tags, values);
  gmsh::view::write(view, out, true);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "--help" || mode == "-h") {
    std::cout << "hyperslice-gmsh: Gmsh's SDK in a process of its own, run by hyperslice (import of .msh, gmsh-part)\n"
                 "usage: hyperslice-gmsh read MESH.msh OUT | part OUT.msh SIZE VERSION BINARY\n";
    return 0;
  }
  // The answer and our stderr live in hyperslice's scratch folder: removed should we be
  // stopped, or hyperslice die.
  if (mode == "read" && argc == 4) {
    hs::detail::remove_scratch_when_stopped(argv[3]);
    (void)hs::detail::limit_memory_to_available();  // best effort: Gmsh allocates what the file declares
  }
  try {
    if (mode == "read" && argc == 4) read_mesh(argv[2], argv[3]);
    else if (mode == "part" && argc == 6) make_part(argv[2], std::atof(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]) != 0);
    else {
      std::cerr << "usage: hyperslice-gmsh read MESH.msh OUT | part OUT.msh SIZE VERSION BINARY (run by hyperslice)\n";
      return 2;
    }
  } catch (const std::string& e) {
    std::cerr << e << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
