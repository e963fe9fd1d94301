// The OpenCL path: the programs of engine/slice_program.h and the others over ClPath, the
// Connection Machine emulated (one work-item per virtual processor).
#include <memory>
#include <stdexcept>
#include <string>

#include "cl/runtime.h"
#include "engine/cl_path.h"
#include "engine/engine_internal.h"
#include "engine/program_engine.h"

namespace hs {

std::unique_ptr<Engine> make_opencl_engine(const EngineOptions& o, std::shared_ptr<const ResidentComplex> r,
                                           std::shared_ptr<LiveBlocks> blocks) {
  try {
    return std::make_unique<ProgramEngine<ClPath>>(o, std::move(r), std::move(blocks), o.device, o.profile,
                                                   o.zero_copy);
  } catch (const cl::Error& e) {
    throw DeviceError(std::string("OpenCL error in ") + e.what() + " (code " + std::to_string(e.err()) + ")");
  }
}

std::vector<std::string> list_opencl_devices() {
  std::vector<std::string> out;
  const auto all = enumerate_cl_devices();
  for (std::size_t i = 0; i < all.size(); ++i) out.push_back(std::to_string(i) + ": " + all[i].description);
  return out;
}

}  // namespace hs
