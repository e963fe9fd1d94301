#include "jobs/selfcheck_job.h"

#include <iomanip>
#include <memory>
#include <sstream>

#include "complex/complex_file.h"
#include "files/error.h"
#include "io/surface_writers.h"

namespace hs {

namespace {

std::string fixed(double x, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

}  // namespace

SelfCheckResult run_selfcheck_job(const SelfCheckJob& job) {
  if (!job.output.empty()) check_double_points_path(job.output);
  const TetComplex c = load_valid_complex(job.file);
  if (!(job.max_pairs >= 1)) throw ArgumentError("--max-pairs must be at least 1");
  const SelfCheckEstimate estimate = check_selfcheck_input(c, job.max_pairs);
  if (job.estimate) job.estimate(estimate.candidate_pairs);
  std::unique_ptr<Engine> engine = make_engine(c, job.engine);
  SelfCheckResult r;
  r.file = job.file;
  r.output = job.output;
  r.device = engine->device();
  r.check = run_selfcheck(*engine);
  const SelfCheck& s = r.check;
  if (!job.output.empty()) {
    SectionLabels labels;
    labels.texts.push_back({"complex", job.file});
    labels.texts.push_back({"what", "double points in R^4 (x, y, z; w as a point array)"});
    labels.numbers.push_back({"pairs", static_cast<double>(s.pairs.size())});
    labels.numbers.push_back({"euler", static_cast<double>(s.topology.euler)});
    labels.numbers.push_back({"components", static_cast<double>(s.topology.components)});
    write_double_points(s.surface.position, s.surface.triangles, job.output, nullptr, labels);
  }
  return r;
}

nlohmann::ordered_json to_json(const SelfCheckResult& r) {
  const SelfCheck& s = r.check;
  nlohmann::ordered_json j;
  j["file"] = r.file;
  j["backend"] = s.backend;
  j["device"] = r.device;
  j["tetrahedra"] = s.tets;
  j["embedded"] = s.embedded();
  j["candidates"] = s.candidates;
  j["pairs"] = s.pairs.size();
  nlohmann::ordered_json parts = nlohmann::ordered_json::array();
  for (const auto& part : s.components)
    parts.push_back({{"surface", part.name()},
                     {"euler", part.euler},
                     {"orientable", part.orientable},
                     {"boundary_curves", part.boundary_curves},
                     {"triangles", part.faces}});
  j["double_points"] = {{"triangles", s.surface.num_triangles()},
                        {"vertices", s.surface.position.size()},
                        {"components", s.topology.components},
                        {"euler", s.topology.euler},
                        {"watertight", s.topology.watertight},
                        {"area", s.area},
                        {"surfaces", parts}};
  j["index_bytes"] = s.index_bytes;
  j["stages_ms"] = {{"index", s.index_ms},
             {"search", s.search_ms},
             {"weld", s.weld_ms},
             {"total", s.index_ms + s.search_ms + s.weld_ms}};
  if (!r.output.empty()) j["output"] = r.output;
  return j;
}

std::string describe(const SelfCheckResult& r) {
  const SelfCheck& s = r.check;
  std::ostringstream o;
  o << r.file << ": " << (s.embedded() ? "embedded" : "immersed: " + std::to_string(s.pairs.size()) + " pairs") << " ("
    << s.tets << " tetrahedra, " << s.candidates << " candidate pairs tested, " << s.backend << ")\n";
  if (!s.embedded()) {
    o << "  double points: " << s.surface.num_triangles() << " triangles in R^4, area " << fixed(s.area, 4) << ", "
      << s.topology.components << (s.topology.components == 1 ? " component" : " components")
      << ", Euler characteristic " << s.topology.euler;
    // The first dozen surfaces by name; a dense image has tens of thousands (--json lists all).
    std::string names;
    constexpr std::size_t kNamed = 12;
    for (std::size_t k = 0; k < s.components.size() && k < kNamed; ++k)
      names += (names.empty() ? "" : ", ") + s.components[k].name();
    if (s.components.size() > kNamed) names += ", ... (" + std::to_string(s.components.size() - kNamed) + " more)";
    if (!names.empty()) o << " (" << names << ")";
    o << "\n";
  }
  // The search walks a tree of boxes (engine/double_points.h).
  o << "  time: tree " << fixed(s.index_ms, 1) << " ms (" << fixed(s.index_bytes / 1048576.0, 1) << " MiB), search "
    << fixed(s.search_ms, 1) << " ms, weld " << fixed(s.weld_ms, 1) << " ms\n";
  if (!r.output.empty()) o << "  wrote " << r.output << "\n";
  return o.str();
}

}  // namespace hs
