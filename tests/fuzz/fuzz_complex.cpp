// libFuzzer target: the complex file's loader, then validation, then one slice by the
// sequential path (which runs the kernels' per-processor functions), on arbitrary bytes.
//
// The input's checksum (version 1) or digest (version 2) is recomputed before parsing, so mutations reach the structural checks
// instead of stopping at the checksum (tested on its own in test_io.cpp). Oracles: no crash,
// no sanitizer report, and a complex that validate() accepts as closed slices watertight.
//
//   scripts/fuzz.sh [SECONDS]     builds build-fuzz/ with clang and runs this on a seed corpus
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "files/checksum.h"
#include "complex/complex_file.h"
#include "complex/validate.h"
#include "engine/engine.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kHeaderV1 = 48, kChecksumAtV1 = 40, kHeaderV2 = 128;
  std::vector<char> bytes(data, data + size);
  std::uint32_t version = 0;
  if (size >= 12) std::memcpy(&version, bytes.data() + 8, 4);
  if (version == 2 && size >= kHeaderV2) {
    hs::reseal_complex_file(bytes.data(), size);
  } else if (size >= kHeaderV1) {
    const std::uint64_t sum = hs::checksum64(bytes.data() + kHeaderV1, size - kHeaderV1);
    std::memcpy(bytes.data() + kChecksumAtV1, &sum, sizeof sum);
  }
  hs::TetComplex c;
  try {
    c = hs::parse_complex("fuzz-input", bytes.data(), bytes.size());
  } catch (const hs::FileError&) {
    return 0;
  }
  const hs::Validation v = hs::validate(c);
  // The engine on everything that loads, validated or not: it guards itself.
  try {
    auto engine = hs::make_engine(c, {hs::Backend::Serial});
    hs::Surface s;
    for (double d : {-0.3, 0.1, 0.6}) {
      engine->slice(hs::Hyperplane::make({0.2, -0.3, 0.4, 0.85}, d), s);
      const hs::SurfaceTopology top = hs::analyze(s);
      if (v.ok && v.topology.closed && !top.watertight) __builtin_trap();
    }
  } catch (const std::invalid_argument&) {
    // refused by the engine's structural check
  } catch (const std::length_error&) {
    // beyond what the packed gluings hold
  }
  return 0;
}
