// libFuzzer target: imported meshes (import/tet_mesh.h, import/import.h) on arbitrary bytes
// (fuzz::import_input): the first byte picks the format (.vtu, .vtk or .msh, read by VTK or by
// Gmsh in hyperslice-gmsh); what reads becomes a complex, validated. Oracles: no crash, no
// sanitizer report, no hang, and only the documented errors for what is refused.
//
//   scripts/fuzz.sh SECONDS import     builds build-fuzz/ and runs this on a seed corpus
#include <cstddef>
#include <cstdint>

#define HS_FUZZ_IMPORT
#include "fuzz/untrusted_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)hs::fuzz::import_input(data, size, "/tmp");
  return 0;
}
