// `hyperslice mesh` as a library call: a model (built in, or a description file) triangulated
// into a complex file, and what the meshing did.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "complex/complex.h"
#include "meshing/mesher.h"

namespace hs {

struct MeshJob {
  std::string model = "torus3";  // torus3, graph3, klein3, sphere3, or a FILE.toml
  std::int64_t sites = 6500;
  int level = 3;  // sphere3
  std::uint64_t seed = 1;
  std::map<std::string, double> params;
  std::string curvature = "max";  // max or gauss
  int lattice = 0;
  std::string density = "image";    // image or paper
  std::string seams = "delaunay";   // delaunay or constrained
  int relax = -1;                   // Lloyd iterations; -1: the density's default
  int slivers = -1;                 // rounds of sliver removal; -1: the default
  std::string triangulator;         // the seams' Delaunay step: cgal or tetgen; empty: the default
  std::string output, vtu, vtu_projection = "xyz";
  bool compress = true;  // the .vtu's arrays zlib-compressed (false: raw)
  ProgressFn progress;  // a line at the start of each long step (and the save)
};

struct MeshResult {
  std::string file;
  TetComplex complex;
  MeshReport report;
  double peak_rss_mib = 0.0;
};

// Checks every output before the work (a typo in -o costs nothing), refuses a request beyond
// the machine's memory with its estimate, meshes, and writes the .hsc (and the .vtu) together
// or not at all. Throws ArgumentError for a bad option or a request too large, FileError for
// an output that cannot be written or a description file that is wrong, and what the mesher
// throws.
MeshResult run_mesh_job(const MeshJob& job);

// The mesh command's --json object and text.
nlohmann::ordered_json to_json(const MeshResult& r);
std::string describe(const MeshResult& r);

// The models `mesh --model` takes: the built-in ones and the description files of a folder
// (the models command).
struct ModelList {
  std::vector<std::pair<std::string, std::string>> builtin;  // name, what it is
  std::vector<std::pair<std::string, std::string>> files;    // path, the description's name
};
ModelList list_models(const std::string& folder);
nlohmann::ordered_json to_json(const ModelList& m);
std::string describe(const ModelList& m);

}  // namespace hs
