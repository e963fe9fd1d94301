// `hyperslice import` as a library call: a tetrahedral mesh with point fields (VTK, Gmsh) into
// a complex file, and what the import did.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "complex/complex.h"
#include "import/import.h"

namespace hs {

struct ImportJob {
  std::string file;  // .vtu, .vtk or .msh
  std::string output, vtu, vtu_projection = "xyz";
  bool compress = true;  // the .vtu's arrays zlib-compressed (false: raw)
  ImportOptions options;    // the field (and its scale) or the 4-positions
  ImportProgress progress;  // a line per stage, and a line a second between them
};

struct ImportResult {
  std::string file, input;
  TetComplex complex;
  ImportReport report;
  double seconds = 0.0, peak_rss_mib = 0.0;
  // "N points lie where another point lies ...": a mesh that is not conforming (kept apart).
  std::string warning;
};

// Checks every output before reading, reads the mesh (in a reader process of its own,
// import/helper_process.h), makes the complex and writes the .hsc (and the .vtu) together or
// not at all. Throws ArgumentError without a field or 4-positions (naming the file's point
// arrays), FileError for an input that cannot be read or an output that cannot be written.
ImportResult run_import_job(const ImportJob& job);

// The import command's --json object and text.
nlohmann::ordered_json to_json(const ImportResult& r);
std::string describe(const ImportResult& r);

}  // namespace hs
