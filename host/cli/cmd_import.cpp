// hyperslice import: a tetrahedral mesh with point fields (VTK, Gmsh) into a complex.
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/options.h"
#include "files/progress_ticker.h"
#include "complex/complex_file.h"
#include "complex/vtu_export.h"
#include "import/gmsh_part.h"
#include "import/import.h"
#include "perf/memory.h"
#include "perf/timing.h"

namespace hs::cli {

namespace {

struct ImportArgs {
  std::string file, output, vtu, field, position4, vtu_projection = "xyz";
  double field_scale = 1.0;
  bool json = false, quiet = false;
};

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (true) {
    const auto comma = text.find(',', at);
    out.push_back(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (out.back().empty()) throw std::invalid_argument("--position4 '" + text + "': an empty array name");
    if (comma == std::string::npos) return out;
    at = comma + 1;
  }
}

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

void run_import(const ImportArgs& a) {
  check_output_path(a.output);
  if (!a.vtu.empty()) check_output_path(a.vtu);
  if (!a.vtu.empty() && same_file(a.vtu, a.output)) throw std::invalid_argument("--vtu and -o name the same file");
  const VtuProjection projection = parse_vtu_projection(a.vtu_projection);
  ImportOptions o;
  o.field = a.field;
  o.field_scale = a.field_scale;
  if (!a.position4.empty()) o.position4 = split_names(a.position4);
  ImportProgress progress;
  if (!a.quiet) progress = [](const std::string& line) { progress_line("import", line); };
  if (progress) progress("read: " + a.file);
  Stopwatch read_clock;
  const TetMesh mesh = read_tet_mesh(a.file);
  const double read_seconds = read_clock.seconds();
  if (o.field.empty() && o.position4.empty())
    throw std::invalid_argument("import: give --field NAME (the isosurfaces of a scalar field) or --position4 (an immersion); " +
                                a.file + " has the point arrays " + mesh.array_names());
  ImportReport report;
  report.stages.push_back({"read", read_seconds});
  TetComplex c;
  {
    // Its stages print a line each; between them a line a second with an estimate (measured
    // here: about 1.3 microseconds per tetrahedron, 8.1 s for 5.7 million with the read).
    ProgressTicker ticker(progress, "import", 1.3e-6 * double(mesh.num_tets()));
    c = complex_from_mesh(mesh, o, &report, progress);
  }
  if (progress) progress("save: " + a.output);
  Stopwatch save_clock;
  OutputSet outputs;
  save_complex(c, a.output, &outputs);
  if (!a.vtu.empty()) write_vtu(c, a.vtu, &outputs, projection);
  outputs.commit();
  report.stages.push_back({"save", save_clock.seconds()});
  double total = 0;
  for (const auto& st : report.stages) total += st.seconds;
  const Topology& t = report.topology;
  if (a.json) {
    nlohmann::ordered_json j;
    j["file"] = a.output;
    j["input"] = a.file;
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
    j["seconds"] = total;
    j["peak_rss_mib"] = peak_rss_mib();
    nlohmann::ordered_json stages = nlohmann::ordered_json::object();
    for (const auto& st : report.stages) stages[st.name] = st.seconds;
    j["stages"] = stages;
    print_json(j);
    return;
  }
  std::cout << "imported " << a.file << " (" << report.format << ") -> " << a.output << "\n";
  if (c.is_graph())
    std::cout << "  the graph of '" << c.field_name << "' scaled by " << c.field_scale << ": the isosurface "
              << c.field_name << " = f is the section w = " << c.field_scale << " f\n";
  std::cout << "  " << t.vertices << " vertices, " << t.tets << " tetrahedra; Euler characteristic " << t.euler << "; "
            << (t.closed ? "closed" : "with boundary (Euler characteristic " + std::to_string(t.boundary_euler) + ")")
            << ", " << (t.orientable ? "orientable" : "non-orientable") << "\n";
  if (!report.skipped_solids.empty())
    std::cout << "  skipped (not linear tetrahedra): " << counts_text(report.skipped_solids) << "\n";
  if (!report.ignored_lower_dim.empty())
    std::cout << "  ignored lower-dimensional cells: " << counts_text(report.ignored_lower_dim) << "\n";
  if (report.unused_points > 0) std::cout << "  " << report.unused_points << " points of no tetrahedron dropped\n";
  if (report.reoriented > 0) std::cout << "  " << report.reoriented << " tetrahedra reoriented\n";
  if (report.coincident_points > 0)
    std::cerr << "import: warning: " << report.coincident_points
              << " points lie where another point lies without being it: the mesh is not conforming there "
                 "(kept apart, not merged)\n";
  std::cout << "  time";
  for (const auto& st : report.stages) std::cout << " " << st.name << " " << std::fixed << std::setprecision(3) << st.seconds;
  std::cout << " s; total " << total << " s; peak memory " << std::setprecision(0) << peak_rss_mib() << " MiB\n"
            << std::defaultfloat;
}

}  // namespace

void add_gmsh_part_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  auto o = std::make_shared<GmshPartOptions>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "gmsh-part", "Make the worked example's data: a CAD part meshed by Gmsh with a 'temperature' point field (.msh)");
  cmd->add_option("-o,--output", *path, "output mesh (.msh)")->required();
  cmd->add_option("--size", o->size, "target tetrahedron edge length (0.005..1)")->capture_default_str();
  cmd->add_option("--msh-version", o->msh_version, "2 (MSH 2.2) or 4 (MSH 4.1)")->capture_default_str();
  cmd->add_flag("--binary", o->binary, "binary .msh instead of ASCII");
  cmd->add_flag("-q,--quiet", *quiet, "no progress on stderr");
  cmd->callback([path, o, quiet] {
    if (!*quiet) progress_line("gmsh-part", "meshing the part with Gmsh, size " + std::to_string(o->size));
    Stopwatch clock;
    make_gmsh_part(*path, *o);
    std::cout << "wrote " << *path << ": a box less a cylinder, meshed by Gmsh (size " << o->size
              << "), point field 'temperature'; " << std::fixed << std::setprecision(2) << clock.seconds() << " s\n"
              << std::defaultfloat;
  });
}

void add_import_command(CLI::App& app) {
  auto a = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "import", "Import a tetrahedral mesh with point fields (.vtu, .vtk through VTK; .msh through Gmsh) as a complex");
  cmd->add_option("file", a->file, "the mesh: .vtu, .vtk or .msh")->required();
  auto* field = cmd->add_option("--field", a->field,
                                "a scalar point array F: the complex is the graph (x, y, z, K F), its sections by w = K f are "
                                "the isosurfaces F = f");
  cmd->add_option("--field-scale", a->field_scale, "K, finite and nonzero")->capture_default_str()->needs(field);
  cmd->add_option("--position4", a->position4,
                  "the immersion in R^4: one 4-component point array (the R4 of 'mesh --vtu') or four names X,Y,Z,W")
      ->excludes(field);
  cmd->add_option("-o,--output", a->output, "output complex file (.hsc)")->required();
  cmd->add_option("--vtu", a->vtu, "also write the complex as VTK XML UnstructuredGrid");
  cmd->add_option("--vtu-projection", a->vtu_projection,
                  "the .vtu's points from R^4: xyz (drop w), xyw, xzw, yzw, or stereographic")
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "print one JSON object instead of the summary");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress on stderr");
  cmd->callback([a] { run_import(*a); });
}

}  // namespace hs::cli
