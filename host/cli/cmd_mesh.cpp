// hyperslice mesh: build a tet complex from a model and save it.
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/options.h"
#include "complex/complex_file.h"
#include "complex/vtu_export.h"
#include "meshing/description.h"
#include "meshing/memory_estimate.h"
#include "meshing/mesher.h"
#include "meshing/sphere3.h"
#include "perf/memory.h"
#include "perf/timing.h"

namespace hs::cli {

namespace {

struct MeshArgs {
  std::string model = "torus3";
  std::int64_t sites = 6500;
  int level = 3;
  std::uint64_t seed = 1;
  std::vector<std::string> params;
  std::string curvature = "max";
  int lattice = 0;
  std::string output, vtu, vtu_projection = "xyz";
  bool json = false, quiet = false;
};

std::map<std::string, double> parse_params(const std::vector<std::string>& items) {
  std::map<std::string, double> out;
  for (const auto& s : items) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--param '" + s + "': expected NAME=VALUE");
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(s.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() - eq - 1)
      throw std::invalid_argument("--param '" + s + "': '" + s.substr(eq + 1) + "' is not a number");
    out[s.substr(0, eq)] = v;
  }
  return out;
}

// Refuses a request beyond what this machine can give, with the estimate.
void check_memory(std::uint64_t needed, const std::string& what) {
  const std::uint64_t available = available_memory_bytes();
  if (available > 0 && needed > available)
    throw std::invalid_argument(what + " needs about " + std::to_string(needed >> 20) + " MiB; this machine has " +
                                std::to_string(available >> 20) + " MiB available");
}

void run_mesh(const MeshArgs& a) {
  MeshReport report;
  ProgressFn progress;
  if (!a.quiet) progress = [](const std::string& line) { progress_line("mesh", line); };
  // Every output is checked before the work, so a typo in -o costs nothing.
  check_output_path(a.output);
  if (!a.vtu.empty()) check_output_path(a.vtu);
  if (!a.vtu.empty() && same_file(a.vtu, a.output)) throw std::invalid_argument("--vtu and -o name the same file");
  const VtuProjection projection = parse_vtu_projection(a.vtu_projection);
  TetComplex c;
  if (a.model == "sphere3") {
    if (!a.params.empty()) throw std::invalid_argument("sphere3 takes no --param (use --level)");
    if (a.level < 0 || a.level > 6) throw std::invalid_argument("--level must be 0..6, got " + std::to_string(a.level));
    check_memory(estimate_sphere3_bytes(a.level), "sphere3 at --level " + std::to_string(a.level));
    c = make_sphere3(a.level, &report, progress);
  } else {
    const bool described = a.model.size() > 5 && a.model.substr(a.model.size() - 5) == ".toml";
    Model m = described ? load_model_description(a.model, parse_params(a.params)) : make_model(a.model, parse_params(a.params));
    SiteOptions o;
    o.sites = a.sites;
    o.seed = a.seed;
    o.lattice = a.lattice;
    if (a.curvature == "max") o.measure = CurvatureMeasure::MaxPrincipal;
    else if (a.curvature == "gauss") o.measure = CurvatureMeasure::GaussKronecker;
    else throw std::invalid_argument("--curvature must be max or gauss, got '" + a.curvature + "'");
    check_memory(estimate_mesh_bytes(o), "meshing " + std::to_string(a.sites) + " sites (lattice " +
                                             std::to_string(lattice_size(o)) + "^3)");
    c = mesh_model(m, o, &report, progress);
  }
  if (progress) progress("save: " + a.output);
  Stopwatch save_clock;
  OutputSet outputs;  // the .hsc and the .vtu land together or not at all
  save_complex(c, a.output, &outputs);
  if (!a.vtu.empty()) write_vtu(c, a.vtu, &outputs, projection);
  outputs.commit();
  report.stages.push_back({"save", save_clock.seconds()});
  const Topology& top = report.topology;
  if (a.json) {
    nlohmann::ordered_json j;
    j["file"] = a.output;
    j["provenance"] = c.provenance;
    j["sites"] = report.sites;
    j["steiner_points"] = report.steiner_points;
    j["vertices"] = top.vertices;
    j["tets"] = top.tets;
    j["euler"] = top.euler;
    j["closed"] = top.closed;
    j["orientable"] = top.orientable;
    j["seconds"] = report.total_seconds();
    j["peak_rss_mib"] = peak_rss_mib();
    nlohmann::ordered_json stages = nlohmann::ordered_json::object();
    for (const auto& s : report.stages) stages[s.name] = s.seconds;
    j["stages"] = stages;
    print_json(j);
    return;
  }
  std::cout << "meshed " << c.provenance << " -> " << a.output << "\n";
  if (c.has_param())
    std::cout << "  sites " << report.sites << " (corners " << report.corners << ", edges " << report.on_edges
              << ", facets " << report.on_facets << ", interior " << report.interior << "), Steiner points "
              << report.steiner_points << "\n";
  std::cout << "  " << top.vertices << " vertices, " << top.edges << " edges, " << top.facets << " facets, "
            << top.tets << " tetrahedra; Euler characteristic " << top.euler << "; "
            << (top.closed ? "closed" : "with boundary") << ", " << (top.orientable ? "orientable" : "non-orientable")
            << "\n  time";
  for (const auto& s : report.stages) std::cout << " " << s.name << " " << std::fixed << std::setprecision(3) << s.seconds;
  std::cout << " s; total " << report.total_seconds() << " s; peak memory " << std::setprecision(0)
            << peak_rss_mib() << " MiB\n";
}

}  // namespace

void add_models_command(CLI::App& app) {
  auto folder = std::make_shared<std::string>(shipped_models_folder());
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("models", "List the built-in models and the shipped description files");
  cmd->add_option("--folder", *folder, "folder of description files")->capture_default_str();
  cmd->add_flag("--json", *json, "one JSON object");
  cmd->callback([folder, json] {
    const std::vector<std::pair<std::string, std::string>> builtin{
        {"torus3", "the paper's 3-torus (parameters a, b)"},
        {"graph3", "the graph of x^2 + y^2 + z^2 over [-1, 1]^3: a ball with boundary"},
        {"klein3", "the Klein bottle x circle, spun: non-orientable (parameters r, a)"},
        {"sphere3", "the unit 3-sphere, the 16-cell subdivided (--level)"}};
    const std::vector<DescribedModel> files = list_model_descriptions(*folder);
    if (*json) {
      nlohmann::ordered_json j;
      j["builtin"] = nlohmann::ordered_json::array();
      for (const auto& [n, d] : builtin) j["builtin"].push_back({{"model", n}, {"about", d}});
      j["files"] = nlohmann::ordered_json::array();
      for (const auto& f : files) j["files"].push_back({{"file", f.file}, {"name", f.name}});
      print_json(j);
      return;
    }
    for (const auto& [n, d] : builtin) std::cout << "  --model " << n << "  " << d << "\n";
    for (const auto& f : files) std::cout << "  --model " << f.file << "  " << f.name << "\n";
  });
}

void add_mesh_command(CLI::App& app) {
  auto a = std::make_shared<MeshArgs>();
  CLI::App* cmd = app.add_subcommand("mesh", "Triangulate a model into a closed tet complex and save it");
  cmd->add_option("--model", a->model, "torus3 (the paper's 3-torus), graph3 (the graph of x^2+y^2+z^2 over [-1,1]^3: a ball with boundary), klein3 (the Klein bottle x circle, non-orientable), sphere3 (the unit 3-sphere), or a description file FILE.toml (mesh/models/)")
      ->capture_default_str();
  cmd->add_option("--sites", a->sites, "sites in P (torus3)")->capture_default_str()->check(CLI::Range(8, 100000000));
  cmd->add_option("--level", a->level, "edge-midpoint subdivisions of the 16-cell (sphere3), 0..6")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "random seed; the same seed gives the same file bit for bit")
      ->check(CLI::Validator(
          [](const std::string& v) { return v.find('-') == std::string::npos ? "" : "must not be negative"; }, "", ""))
      ->capture_default_str();
  cmd->add_option("--param", a->params, "model parameter NAME=VALUE (torus3: a=4, b=2; a - 1 > b > 1)");
  cmd->add_option("--curvature", a->curvature, "site density from max (largest principal curvature) or gauss")
      ->capture_default_str();
  cmd->add_option("--lattice", a->lattice, "curvature lattice nodes per axis (0: automatic, else 2..1024)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](const std::string& v) {
            int n = -1;
            try {
              n = std::stoi(v);
            } catch (const std::exception&) {
            }
            return n == 0 || (n >= 2 && n <= 1024) ? "" : "must be 0 (automatic) or 2..1024, got " + v;
          },
          "", ""));
  cmd->add_option("-o,--output", a->output, "output complex file (.hsc)")->required();
  cmd->add_option("--vtu", a->vtu, "also write the tetrahedra as VTK XML UnstructuredGrid");
  cmd->add_option("--vtu-projection", a->vtu_projection,
                  "the .vtu's points from R^4: xyz (drop w), xyw, xzw, yzw, or stereographic (from the top of the "
                  "bounding sphere: a 3-sphere one to one)")
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "print one JSON object instead of the summary");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress on stderr");
  cmd->callback([a] { run_mesh(*a); });
}

}  // namespace hs::cli
