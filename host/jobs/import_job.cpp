#include "jobs/import_job.h"

#include <iomanip>
#include <map>
#include <sstream>

#include "complex/complex_file.h"
#include "complex/vtu_export.h"
#include "files/atomic_file.h"
#include "files/error.h"
#include "files/progress_ticker.h"
#include "perf/memory.h"
#include "perf/timing.h"

namespace hs {

namespace {

nlohmann::ordered_json counts_json(const std::map<std::string, std::int64_t>& m) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, v] : m) j[k] = v;
  return j;
}

std::string counts_text(const std::map<std::string, std::int64_t>& m) {
  std::string s;
  for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + std::to_string(v) + " " + k;
  return s;
}

}  // namespace

ImportResult run_import_job(const ImportJob& job) {
  check_output_path(job.output);
  if (!job.vtu.empty()) check_output_path(job.vtu);
  if (!job.vtu.empty() && same_file(job.vtu, job.output)) throw ArgumentError("--vtu and -o name the same file");
  const VtuProjection projection = parse_vtu_projection(job.vtu_projection);
  const ImportProgress& progress = job.progress;
  if (progress) progress("read: " + job.file);
  Stopwatch read_clock;
  const TetMesh mesh = read_tet_mesh(job.file);
  const double read_seconds = read_clock.seconds();
  if (job.options.field.empty() && job.options.position4.empty())
    throw ArgumentError(
        "import: give --field NAME (the isosurfaces of a scalar field) or --position4 (an immersion); " + job.file +
        " has the point arrays " + mesh.array_names());
  ImportResult r;
  r.file = job.output;
  r.input = job.file;
  r.report.stages.push_back({"read", read_seconds});
  {
    // Its stages print a line each; between them a line a second with an estimate (measured
    // here: about 1.3 microseconds per tetrahedron, 8.1 s for 5.7 million with the read).
    ProgressTicker ticker(progress, "import", 1.3e-6 * double(mesh.num_tets()));
    r.complex = complex_from_mesh(mesh, job.options, &r.report, progress);
  }
  if (progress) progress("save: " + job.output);
  Stopwatch save_clock;
  OutputSet outputs;
  save_complex(r.complex, job.output, &outputs);
  if (!job.vtu.empty()) write_vtu(r.complex, job.vtu, &outputs, projection, job.compress);
  outputs.commit();
  r.report.stages.push_back({"save", save_clock.seconds()});
  for (const auto& st : r.report.stages) r.seconds += st.seconds;
  r.peak_rss_mib = peak_rss_mib();
  if (r.report.coincident_points > 0)
    r.warning = std::to_string(r.report.coincident_points) +
                " points lie where another point lies without being it: the mesh is not conforming there "
                "(kept apart, not merged)";
  return r;
}

nlohmann::ordered_json to_json(const ImportResult& r) {
  const TetComplex& c = r.complex;
  const ImportReport& report = r.report;
  const Topology& t = report.topology;
  nlohmann::ordered_json j;
  j["file"] = r.file;
  j["input"] = r.input;
  j["format"] = report.format;
  j["provenance"] = c.provenance;
  if (c.is_graph()) j["field"] = {{"name", c.field_name}, {"scale", c.field_scale}};
  j["file_points"] = report.file_points;
  j["file_tets"] = report.file_tets;
  j["skipped_solids"] = counts_json(report.skipped_solids);
  j["ignored_lower_dim"] = counts_json(report.ignored_lower_dim);
  j["unused_points"] = report.unused_points;
  j["coincident_points"] = report.coincident_points;
  j["reoriented"] = report.reoriented;
  j["vertices"] = t.vertices;
  j["tets"] = t.tets;
  j["euler"] = t.euler;
  j["closed"] = t.closed;
  j["boundary_euler"] = t.boundary_euler;
  j["orientable"] = t.orientable;
  j["seconds"] = r.seconds;
  j["peak_rss_mib"] = r.peak_rss_mib;
  nlohmann::ordered_json stages = nlohmann::ordered_json::object();
  for (const auto& st : report.stages) stages[st.name] = st.seconds;
  j["stages"] = stages;
  return j;
}

std::string describe(const ImportResult& r) {
  const TetComplex& c = r.complex;
  const ImportReport& report = r.report;
  const Topology& t = report.topology;
  std::ostringstream o;
  o << "imported " << r.input << " (" << report.format << ") -> " << r.file << "\n";
  if (c.is_graph())
    o << "  the graph of '" << c.field_name << "' scaled by " << c.field_scale << ": the isosurface " << c.field_name
      << " = f is the section w = " << c.field_scale << " f\n";
  o << "  " << t.vertices << " vertices, " << t.tets << " tetrahedra; Euler characteristic " << t.euler << "; "
    << (t.closed ? "closed" : "with boundary (Euler characteristic " + std::to_string(t.boundary_euler) + ")") << ", "
    << (t.orientable ? "orientable" : "non-orientable") << "\n";
  if (!report.skipped_solids.empty())
    o << "  skipped (not linear tetrahedra): " << counts_text(report.skipped_solids) << "\n";
  if (!report.ignored_lower_dim.empty())
    o << "  ignored lower-dimensional cells: " << counts_text(report.ignored_lower_dim) << "\n";
  if (report.unused_points > 0) o << "  " << report.unused_points << " points of no tetrahedron dropped\n";
  if (report.reoriented > 0) o << "  " << report.reoriented << " tetrahedra reoriented\n";
  o << "  time";
  for (const auto& st : report.stages) o << " " << st.name << " " << std::fixed << std::setprecision(3) << st.seconds;
  o << " s; total " << r.seconds << " s; peak memory " << std::setprecision(0) << r.peak_rss_mib << " MiB\n";
  return o.str();
}

}  // namespace hs
