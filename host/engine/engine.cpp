#include "engine/engine.h"

#include <algorithm>
#include <memory>

#include "engine/engine_internal.h"

namespace hs {

std::unique_ptr<Engine> make_engine(std::shared_ptr<const ResidentComplex> r, const EngineOptions& o) {
  if (o.backend == Backend::Auto) return make_auto_engine(o, std::move(r));
  if (o.backend == Backend::Serial) return make_serial_engine(o, std::move(r));
  return make_opencl_engine(o, std::move(r));
}

std::unique_ptr<Engine> make_engine(const TetComplex& c, const EngineOptions& o) {
  return make_engine(std::make_shared<const ResidentComplex>(make_resident(c, kScanBlock)), o);
}

std::unique_ptr<Engine> make_engine(const ComplexFile& f, const EngineOptions& o) {
  return make_engine(std::make_shared<const ResidentComplex>(make_resident(f, kScanBlock)), o);
}

double slice_bytes_read(const SliceTraffic& t) {
  const double vertex_share =
      t.vertex_pass ? double(t.vertices) : t.tets ? double(t.vertices) * double(t.classified) / double(t.tets) : 0.0;
  return 32.0 * double(t.blocks) + 2.0 * double(t.live_tets) + 17.0 * double(t.classified) + 16.0 * vertex_share +
         (t.vertex_pass ? 4.0 * double(t.vertices) : 0.0) + 84.0 * double(t.active) +
         160.0 * double(t.surface_vertices) + 16.0 * double(t.triangles);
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
