// hyperslice selfcheck: whether the complex's image crosses itself, and where.
#include <iomanip>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "cli/options.h"
#include "complex/complex_file.h"
#include "engine/engine.h"
#include "io/surface_writers.h"
#include "topology/selfcheck.h"

namespace hs::cli {

namespace {

struct SelfCheckArgs {
  std::string file, output;
  EngineOptions engine;
  bool json = false;
  double max_pairs = kSelfCheckMaxPairs;
};

std::string fixed(double x, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

void run_selfcheck_command(const SelfCheckArgs& a) {
  if (a.file.empty()) throw std::invalid_argument("selfcheck: a complex FILE is required");
  if (!a.output.empty()) check_double_points_path(a.output);
  const TetComplex c = load_valid_complex(a.file);
  if (!(a.max_pairs >= 1)) throw std::invalid_argument("--max-pairs must be at least 1");
  const SelfCheckEstimate estimate = check_selfcheck_input(c, a.max_pairs);
  if (!a.json)
    progress_line("selfcheck", "about " + std::to_string(std::llround(estimate.candidate_pairs)) +
                                   " candidate pairs (boxes overlapping in R^4) to test exactly");
  std::unique_ptr<Engine> engine = make_engine(c, a.engine);
  const SelfCheck s = run_selfcheck(*engine);
  if (!a.output.empty()) {
    SectionLabels labels;
    labels.texts.push_back({"complex", a.file});
    labels.texts.push_back({"what", "double points in R^4 (x, y, z; w as a point array)"});
    labels.numbers.push_back({"pairs", static_cast<double>(s.pairs.size())});
    labels.numbers.push_back({"euler", static_cast<double>(s.topology.euler)});
    labels.numbers.push_back({"components", static_cast<double>(s.topology.components)});
    write_double_points(s.surface.position, s.surface.triangles, a.output, nullptr, labels);
  }
  if (a.json) {
    nlohmann::ordered_json j;
    j["file"] = a.file;
    j["backend"] = s.backend;
    j["device"] = engine->device();
    j["tetrahedra"] = s.tets;
    j["embedded"] = s.embedded();
    j["candidates"] = s.candidates;
    j["pairs"] = s.pairs.size();
    nlohmann::ordered_json parts = nlohmann::ordered_json::array();
    for (const auto& part : s.components)
      parts.push_back({{"surface", part.name()}, {"euler", part.euler}, {"orientable", part.orientable},
                       {"boundary_curves", part.boundary_curves}, {"triangles", part.faces}});
    j["double_points"] = {{"triangles", s.surface.num_triangles()},
                          {"vertices", s.surface.position.size()},
                          {"components", s.topology.components},
                          {"euler", s.topology.euler},
                          {"watertight", s.topology.watertight},
                          {"area", s.area},
                          {"surfaces", parts}};
    j["index_bytes"] = s.index_bytes;
    j["ms"] = {{"index", s.index_ms}, {"search", s.search_ms}, {"weld", s.weld_ms},
               {"total", s.index_ms + s.search_ms + s.weld_ms}};
    if (!a.output.empty()) j["output"] = a.output;
    print_json(j);
    return;
  }
  std::cout << a.file << ": " << (s.embedded() ? "embedded" : "immersed: " + std::to_string(s.pairs.size()) + " pairs")
            << " (" << s.tets << " tetrahedra, " << s.candidates << " candidate pairs tested, " << s.backend << ")\n";
  if (!s.embedded()) {
    std::cout << "  double points: " << s.surface.num_triangles() << " triangles in R^4, area " << fixed(s.area, 4)
              << ", " << s.topology.components << (s.topology.components == 1 ? " component" : " components")
              << ", Euler characteristic " << s.topology.euler;
    // The first dozen surfaces by name; a dense image has tens of thousands (--json lists all).
    std::string names;
    constexpr std::size_t kNamed = 12;
    for (std::size_t k = 0; k < s.components.size() && k < kNamed; ++k)
      names += (names.empty() ? "" : ", ") + s.components[k].name();
    if (s.components.size() > kNamed) names += ", ... (" + std::to_string(s.components.size() - kNamed) + " more)";
    if (!names.empty()) std::cout << " (" << names << ")";
    std::cout << "\n";
  }
  std::cout << "  time: grid " << fixed(s.index_ms, 1) << " ms (" << fixed(s.index_bytes / 1048576.0, 1)
            << " MiB), search " << fixed(s.search_ms, 1) << " ms, weld " << fixed(s.weld_ms, 1) << " ms\n";
  if (!a.output.empty()) std::cout << "  wrote " << a.output << "\n";
}

}  // namespace

void add_selfcheck_command(CLI::App& app) {
  auto a = std::make_shared<SelfCheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "selfcheck", "Whether the complex is embedded in R^4 or crosses itself, and its double-point surface");
  cmd->add_option("file", a->file, "complex file (hyperslice mesh or import)");
  add_backend_option(cmd, a->engine.backend);
  cmd->add_option("-o,--output", a->output,
                  "the double-point surface: .vtp, .ply or .obj (x, y, z of R^4; w as a point array in the .vtp)");
  cmd->add_flag("--json", a->json, "one JSON object: embedded, pairs, the double-point surface, times");
  cmd->add_option("--max-pairs", a->max_pairs,
                  "refuse a complex with more estimated candidate pairs than this (a dense image: quadratic work)")
      ->capture_default_str();
  cmd->callback([a] { run_selfcheck_command(*a); });
}

}  // namespace hs::cli
