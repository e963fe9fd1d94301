// One input of the fuzz targets fuzz_description.cpp and fuzz_import.cpp, as a function: the
// targets run it on what libFuzzer makes, the suite (tests/test_untrusted_inputs.cpp,
// tests/test_import.cpp) on the findings kept in tests/fuzz/regressions-description/ and
// regressions-import/. Each returns "" when the input was read, else the one-line refusal;
// anything else (a crash, a sanitizer report, another exception) is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include "files/atomic_file.h"
#include "meshing/description.h"

namespace hs::fuzz {

// Writes the bytes to `path` (the readers take files by name).
inline void write_input(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// A model description file: loaded (TOML, keys, formulas, requires, identifications), then
// phi at three points of P.
inline std::string description_input(const std::uint8_t* data, std::size_t size, const std::string& folder) {
  const std::string path = folder + "/hs-fuzz-description-" + std::to_string(::getpid()) + ".toml";
  write_input(path, data, size);
  std::string refused;
  try {
    const Model m = load_model_description(path);
    glm::dvec3 lo, hi;
    m.domain.bounding_box(lo, hi);
    for (double t : {0.0, 0.37, 1.0}) (void)m.phi->eval(lo + (hi - lo) * t);
    (void)m.describe();
  } catch (const FileError& e) {
    refused = e.what();
  } catch (const std::invalid_argument& e) {
    refused = e.what();
  }
  ::unlink(path.c_str());
  return refused;
}

}  // namespace hs::fuzz

#ifdef HS_FUZZ_IMPORT
#include "complex/validate.h"
#include "import/import.h"
#include "import/tet_mesh.h"
#include "import/vtk_file.h"

namespace hs::fuzz {

// An imported mesh: the first byte picks the format (.vtu, .vtk or .msh), the rest is the
// file; what reads becomes the graph of its first one-component point array, validated. The
// libraries read in their helper processes, as hyperslice runs them (a crash there is reported
// as the file's problem); the checks hyperslice makes before VTK reads run here too, in this
// process, where the sanitizers see them.
inline std::string import_input(const std::uint8_t* data, std::size_t size, const std::string& folder) {
  if (size < 1) return "empty";
  static const char* const kExtensions[] = {".vtu", ".vtk", ".msh"};
  const std::string path = folder + "/hs-fuzz-import-" + std::to_string(::getpid()) + kExtensions[data[0] % 3];
  write_input(path, data + 1, size - 1);
  std::string refused;
  try {
    if (data[0] % 3 != 2) check_vtk_declarations(path);
    const TetMesh mesh = read_tet_mesh(path);
    for (const PointArray& a : mesh.arrays) {
      if (a.components != 1) continue;
      ImportOptions o;
      o.field = a.name;
      (void)validate(complex_from_mesh(mesh, o));
      break;
    }
  } catch (const FileError& e) {
    refused = e.what();
  } catch (const std::invalid_argument& e) {
    refused = e.what();
  } catch (const std::runtime_error& e) {  // Gmsh's own refusals, relayed by the helper
    refused = e.what();
  }
  ::unlink(path.c_str());
  return refused;
}

}  // namespace hs::fuzz
#endif
