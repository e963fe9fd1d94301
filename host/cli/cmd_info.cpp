// hyperslice info / validate: what a complex file holds, and whether it is a valid complex.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "cli/options.h"
#include "complex/complex_file.h"
#include "complex/validate.h"
#include "engine/resident.h"
#include "topology/selfcheck.h"

namespace hs::cli {

namespace {

struct FileArgs {
  std::string file;
  bool json = false;
  bool selfcheck = false;  // info: also run the self-check (embedded or immersed)
  Backend backend = Backend::Auto;
};

// The self-check of a valid complex for info --selfcheck.
SelfCheck info_selfcheck(const TetComplex& c, const FileArgs& a) {
  EngineOptions o;
  o.backend = a.backend;
  std::unique_ptr<Engine> engine = make_engine(c, o);
  return run_selfcheck(*engine);
}

// With --json a file that cannot be read still gives one object: valid false, the error.
TetComplex load_or_report(const FileArgs& a) {
  try {
    return load_complex(a.file);
  } catch (const FileError& e) {
    if (!a.json) throw;
    nlohmann::ordered_json j;
    j["file"] = a.file;
    j["valid"] = false;
    j["error"] = e.what();
    print_json(j);
    throw ExitStatus{1};
  }
}

void run_info(const FileArgs& a) {
  const TetComplex c = load_or_report(a);
  const Validation v = validate(c);
  const Topology& t = v.topology;
  std::optional<SelfCheck> check;
  if (a.selfcheck && v.ok) check = info_selfcheck(c, a);
  if (a.json) {
    nlohmann::ordered_json j;
    j["file"] = a.file;
    j["provenance"] = c.provenance;
    j["vertices"] = t.vertices;
    j["edges"] = t.edges;
    j["facets"] = t.facets;
    j["tets"] = t.tets;
    j["euler"] = t.euler;
    j["closed"] = t.closed;
    j["orientable"] = t.orientable;
    if (!t.orientable) {
      // A loop of tetrahedra, each glued to the next (and the last to the first), around which
      // orientation reverses; at most 64 of them listed.
      j["orientation_loop_length"] = t.orientation_loop.size();
      j["orientation_loop"] = std::vector<std::int64_t>(
          t.orientation_loop.begin(), t.orientation_loop.begin() + std::min<std::size_t>(64, t.orientation_loop.size()));
    }
    j["oriented"] = t.oriented;
    j["manifold"] = t.manifold;
    j["boundary_facets"] = t.boundary_facets;
    j["boundary_euler"] = t.boundary_euler;
    j["edge_degree"] = {{"min", t.min_edge_degree}, {"mean", t.mean_edge_degree}, {"max", t.max_edge_degree}};
    j["bytes_per_tet"] = device_bytes_per_tet(c);
    j["has_param"] = c.has_param();
    if (c.is_graph()) j["field"] = {{"name", c.field_name}, {"scale", c.field_scale}};
    j["zero_normals"] = t.zero_normals;
    if (check) {
      j["embedded"] = check->embedded();
      j["double_point_pairs"] = check->pairs.size();
    }
    j["valid"] = v.ok;
    j["error"] = v.error;
    print_json(j);
    if (!v.ok) throw ExitStatus{1};
    return;
  }
  std::cout << a.file << ": " << c.provenance << "\n"
            << "  vertices " << t.vertices << ", edges " << t.edges << ", facets " << t.facets
            << ", tetrahedra " << t.tets << "\n"
            << "  Euler characteristic " << t.euler << "; " << (t.closed ? "closed" : "with boundary")
            << " (" << t.boundary_facets << " boundary facets"
            << (t.closed ? std::string() : ", boundary Euler characteristic " + std::to_string(t.boundary_euler))
            << "); " << (t.orientable ? "orientable" : "non-orientable")
            << ", " << (t.oriented ? "consistently oriented" : "not consistently oriented") << "; "
            << (t.manifold ? "a 3-manifold" : "not a 3-manifold") << "\n"
            << "  edge degree min " << t.min_edge_degree << ", mean " << std::fixed << std::setprecision(3)
            << t.mean_edge_degree << ", max " << t.max_edge_degree << "\n"
            << "  device-resident " << std::setprecision(1) << device_bytes_per_tet(c) << " bytes per tetrahedron\n"
            << "  " << (v.ok ? "valid: every invariant holds" : "INVALID: " + v.error) << "\n";
  if (!t.orientable) {
    std::cout << "  orientation reverses around a loop of " << t.orientation_loop.size() << " tetrahedra:";
    for (std::size_t k = 0; k < std::min<std::size_t>(12, t.orientation_loop.size()); ++k)
      std::cout << " " << t.orientation_loop[k];
    std::cout << (t.orientation_loop.size() > 12 ? " ...\n" : "\n");
  }
  if (c.is_graph())
    std::cout << "  the graph of the field '" << c.field_name << "' scaled by " << std::defaultfloat << c.field_scale
              << ": the isosurface " << c.field_name << " = f is the section w = " << c.field_scale << " f\n";
  if (t.zero_normals > 0) std::cout << "  " << t.zero_normals << " vertices have a zero-length 4-normal\n";
  if (check)
    std::cout << "  " << (check->embedded() ? "embedded in R^4 (no two tetrahedra without a common vertex meet)"
                                            : "immersed: " + std::to_string(check->pairs.size()) +
                                                  " pairs of tetrahedra meet (hyperslice selfcheck for the double points)")
              << "\n";
  if (!v.ok) throw ExitStatus{1};
}

void run_validate(const FileArgs& a) {
  const TetComplex c = load_or_report(a);
  const Validation v = validate(c);
  if (a.json) {
    nlohmann::ordered_json j;
    j["file"] = a.file;
    j["valid"] = v.ok;
    j["error"] = v.error;
    j["tet"] = v.tet;
    j["facet"] = v.facet;
    j["zero_normals"] = v.topology.zero_normals;
    print_json(j);
    if (!v.ok) throw ExitStatus{1};
  } else if (v.ok) {
    std::cout << a.file << ": valid (" << v.topology.tets << " tetrahedra, closed "
              << (v.topology.closed ? "yes" : "no") << ", Euler characteristic " << v.topology.euler << ")\n";
  }
  if (!v.ok) throw std::runtime_error(a.file + ": invalid: " + v.error);
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto a = std::make_shared<FileArgs>();
  CLI::App* cmd = app.add_subcommand("info", "Summarize a complex file (counts, topology, memory); exit 1 when it is not a valid complex");
  cmd->add_option("file", a->file, "complex file written by 'hyperslice mesh'")->required();
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->add_flag("--selfcheck", a->selfcheck, "also say whether the complex is embedded or immersed (embedded: true|false)");
  add_backend_option(cmd, a->backend);
  cmd->callback([a] { run_info(*a); });
}

void add_validate_command(CLI::App& app) {
  auto a = std::make_shared<FileArgs>();
  CLI::App* cmd = app.add_subcommand("validate", "Check every invariant of a complex file; exit 1 on the first broken one");
  cmd->add_option("file", a->file, "complex file")->required();
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] { run_validate(*a); });
}

}  // namespace hs::cli
