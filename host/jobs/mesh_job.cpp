#include "jobs/mesh_job.h"

#include <chrono>
#include <iomanip>
#include <sstream>

#include "complex/complex_file.h"
#include "complex/quality.h"
#include "complex/vtu_export.h"
#include "files/atomic_file.h"
#include "files/error.h"
#include "jobs/info_job.h"
#include "meshing/description.h"
#include "meshing/memory_estimate.h"
#include "meshing/sphere3.h"
#include "perf/memory.h"
#include "perf/timing.h"

namespace hs {

namespace {

// Refuses a request beyond what this machine can give, with the estimate.
void check_memory(std::uint64_t needed, const std::string& what) {
  const std::uint64_t available = available_memory_bytes();
  if (available > 0 && needed > available)
    throw ArgumentError(what + " needs about " + std::to_string(needed >> 20) + " MiB; this machine has " +
                        std::to_string(available >> 20) + " MiB available");
}

TetComplex mesh_requested(const MeshJob& job, MeshReport& report) {
  if (job.model == "sphere3") {
    if (!job.params.empty()) throw ArgumentError("sphere3 takes no --param (use --level)");
    if (job.level < 0 || job.level > 6) throw ArgumentError("--level must be 0..6, got " + std::to_string(job.level));
    check_memory(estimate_sphere3_bytes(job.level), "sphere3 at --level " + std::to_string(job.level));
    return make_sphere3(job.level, &report, job.progress);
  }
  const bool described = job.model.size() > 5 && job.model.substr(job.model.size() - 5) == ".toml";
  const Model m = described ? load_model_description(job.model, job.params) : make_model(job.model, job.params);
  SiteOptions o;
  o.sites = job.sites;
  o.seed = job.seed;
  o.lattice = job.lattice;
  if (job.curvature == "max")
    o.measure = CurvatureMeasure::MaxPrincipal;
  else if (job.curvature == "gauss")
    o.measure = CurvatureMeasure::GaussKronecker;
  else
    throw ArgumentError("--curvature must be max or gauss, got '" + job.curvature + "'");
  if (job.density == "image") o.density = SiteDensity::Image;
  else if (job.density == "paper") o.density = SiteDensity::Paper;
  else throw ArgumentError("--density must be image or paper, got '" + job.density + "'");
  if (job.seams == "delaunay") o.seams = Seams::Delaunay;
  else if (job.seams == "constrained") o.seams = Seams::Constrained;
  else throw ArgumentError("--seams must be delaunay or constrained, got '" + job.seams + "'");
  if (job.relax < -1 || job.relax > 100) throw ArgumentError("--relax must be -1..100, got " + std::to_string(job.relax));
  if (job.relax > 0 && o.seams == Seams::Constrained)
    throw ArgumentError("--relax needs --seams delaunay (the constrained faces' sites are fixed)");
  o.relax = job.relax;
  if (job.slivers < -1 || job.slivers > 100)
    throw ArgumentError("--slivers must be -1..100, got " + std::to_string(job.slivers));
  if (job.slivers > 0 && o.seams == Seams::Constrained)
    throw ArgumentError("--slivers needs --seams delaunay (the constrained faces' sites are fixed)");
  o.sliver_rounds = job.slivers;
  if (!job.triangulator.empty()) {
    try {
      o.triangulator = parse_triangulator(job.triangulator);
    } catch (const std::invalid_argument& e) {
      throw ArgumentError(std::string("--triangulator: ") + e.what());
    }
  }
  check_memory(estimate_mesh_bytes(o),
               "meshing " + std::to_string(job.sites) + " sites (lattice " + std::to_string(lattice_size(o)) + "^3)");
  return mesh_model(m, o, &report, job.progress);
}

}  // namespace

MeshResult run_mesh_job(const MeshJob& job) {
  check_output_path(job.output);
  if (!job.vtu.empty()) check_output_path(job.vtu);
  if (!job.vtu.empty() && same_file(job.vtu, job.output)) throw ArgumentError("--vtu and -o name the same file");
  const VtuProjection projection = parse_vtu_projection(job.vtu_projection);
  MeshResult r;
  r.file = job.output;
  r.complex = mesh_requested(job, r.report);
  if (job.progress) job.progress("save: " + job.output);
  Stopwatch save_clock;
  OutputSet outputs;  // the .hsc and the .vtu land together or not at all
  save_complex(r.complex, job.output, &outputs);
  if (!job.vtu.empty()) write_vtu(r.complex, job.vtu, &outputs, projection, job.compress);
  outputs.commit();
  r.report.stages.push_back({"save", save_clock.seconds()});
  r.peak_rss_mib = peak_rss_mib();
  return r;
}

nlohmann::ordered_json to_json(const MeshResult& r) {
  const Topology& top = r.report.topology;
  nlohmann::ordered_json j;
  j["file"] = r.file;
  j["provenance"] = r.complex.provenance;
  j["sites"] = r.report.sites;
  j["steiner_points"] = r.report.steiner_points;
  j["seams"] = r.report.seams;
  if (r.report.seams == "delaunay") {
    j["seam_copies"] = r.report.seam_copies;
    j["relaxed"] = r.report.relaxed;
    j["sliver_sites_moved"] = r.report.sliver_sites_moved;
    j["metric_scale"] = {r.report.metric_scale[0], r.report.metric_scale[1], r.report.metric_scale[2]};
  }
  if (r.report.chord_error >= 0.0) j["chord_error"] = r.report.chord_error;
  j["vertices"] = top.vertices;
  j["tets"] = top.tets;
  j["euler"] = top.euler;
  j["closed"] = top.closed;
  j["orientable"] = top.orientable;
  // The quality is measured here, for the JSON only: timed as a stage of its own.
  const auto start = std::chrono::steady_clock::now();
  j["quality"] = to_json(measure_quality(r.complex));
  const double quality_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  j["seconds"] = r.report.total_seconds() + quality_seconds;
  j["peak_rss_mib"] = r.peak_rss_mib;
  nlohmann::ordered_json stages = nlohmann::ordered_json::object();
  for (const auto& s : r.report.stages) stages[s.name] = s.seconds;
  stages["quality"] = quality_seconds;
  j["stages"] = stages;
  return j;
}

std::string describe(const MeshResult& r) {
  const MeshReport& report = r.report;
  const Topology& top = report.topology;
  std::ostringstream o;
  o << "meshed " << r.complex.provenance << " -> " << r.file << "\n";
  if (r.complex.has_param())
    o << "  sites " << report.sites << " (corners " << report.corners << ", edges " << report.on_edges << ", facets "
      << report.on_facets << ", interior " << report.interior << ")";
  if (r.complex.has_param() && report.seams == "delaunay")
    o << "; Delaunay across the seams (" << report.seam_copies << " copies), " << report.relaxed
      << " Lloyd iterations, chord error " << std::setprecision(3) << report.chord_error << "\n";
  else if (r.complex.has_param())
    o << ", Steiner points " << report.steiner_points << "\n";
  o << "  " << top.vertices << " vertices, " << top.edges << " edges, " << top.facets << " facets, " << top.tets
    << " tetrahedra; Euler characteristic " << top.euler << "; " << (top.closed ? "closed" : "with boundary") << ", "
    << (top.orientable ? "orientable" : "non-orientable") << "\n  time";
  for (const auto& s : report.stages) o << " " << s.name << " " << std::fixed << std::setprecision(3) << s.seconds;
  o << " s; total " << report.total_seconds() << " s; peak memory " << std::setprecision(0) << r.peak_rss_mib
    << " MiB\n";
  return o.str();
}

ModelList list_models(const std::string& folder) {
  ModelList m;
  m.builtin = {{"torus3", "the paper's 3-torus (parameters a, b)"},
               {"graph3", "the graph of x^2 + y^2 + z^2 over [-1, 1]^3: a ball with boundary"},
               {"klein3", "the Klein bottle x circle, spun: non-orientable (parameters r, a)"},
               {"sphere3", "the unit 3-sphere, the 16-cell subdivided (--level)"}};
  for (const DescribedModel& f : list_model_descriptions(folder)) m.files.emplace_back(f.file, f.name);
  return m;
}

nlohmann::ordered_json to_json(const ModelList& m) {
  nlohmann::ordered_json j;
  j["builtin"] = nlohmann::ordered_json::array();
  for (const auto& [n, d] : m.builtin) j["builtin"].push_back({{"model", n}, {"about", d}});
  j["files"] = nlohmann::ordered_json::array();
  for (const auto& [f, n] : m.files) j["files"].push_back({{"file", f}, {"name", n}});
  return j;
}

std::string describe(const ModelList& m) {
  std::ostringstream o;
  for (const auto& [n, d] : m.builtin) o << "  --model " << n << "  " << d << "\n";
  for (const auto& [f, n] : m.files) o << "  --model " << f << "  " << n << "\n";
  return o.str();
}

}  // namespace hs
