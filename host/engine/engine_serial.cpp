// The sequential path: the programs of engine/slice_program.h and the others over HostPath,
// the kernels of kernels/*.cl compiled as C++ and run one work-item after another. It is the
// baseline of every throughput figure and the reference of the parity tests.
#include <memory>

#include "engine/engine_internal.h"
#include "engine/host_path.h"
#include "engine/program_engine.h"

namespace hs {

std::unique_ptr<Engine> make_serial_engine(const EngineOptions& o, std::shared_ptr<const ResidentComplex> r,
                                           std::shared_ptr<LiveBlocks> blocks) {
  return std::make_unique<ProgramEngine<HostPath>>(o, std::move(r), std::move(blocks), o.profile);
}

}  // namespace hs
