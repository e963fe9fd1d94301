// libFuzzer target: model description files (meshing/description.h) on arbitrary bytes: the
// TOML parser, the keys, the formulas (muparser), the requires and the identification checks,
// then phi at a few points of P (fuzz::description_input). Oracles: no crash, no sanitizer
// report, no hang (-timeout), and only FileError or std::invalid_argument for what is refused.
//
//   scripts/fuzz.sh SECONDS description     builds build-fuzz/ and runs this on a seed corpus
#include <cstddef>
#include <cstdint>

#include "fuzz/untrusted_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)hs::fuzz::description_input(data, size, "/tmp");
  return 0;
}
