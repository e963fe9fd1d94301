#include "engine/engine.h"

#include <algorithm>

#include "engine/engine_internal.h"

namespace hs {

std::unique_ptr<Engine> make_engine(const TetComplex& c, const EngineOptions& o) {
  if (o.backend == Backend::Serial) return make_serial_engine(c, o);
  return make_opencl_engine(c, o);
}

std::vector<StageTime> merge_stages(const std::vector<StageTime>& stages) {
  std::vector<StageTime> merged;
  for (const auto& st : stages) {
    auto it = std::find_if(merged.begin(), merged.end(), [&](const StageTime& m) { return m.name == st.name; });
    if (it == merged.end()) merged.push_back(st);
    else it->ms += st.ms;
  }
  return merged;
}

}  // namespace hs
