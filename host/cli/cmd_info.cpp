// hyperslice info / validate: what a complex file holds, and whether it is a valid complex.
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "commands.h"
#include "complex_io.h"
#include "json_writer.h"
#include "validate.h"

namespace hs::cli {

namespace {

struct FileArgs {
  std::string file;
  bool json = false;
};

void print_topology_json(JsonWriter& j, const TetComplex& c, const Validation& v) {
  const Topology& t = v.topology;
  j.field("vertices", t.vertices).field("edges", t.edges).field("facets", t.facets).field("tets", t.tets)
      .field("euler", t.euler).field("closed", t.closed).field("orientable", t.orientable)
      .field("oriented", t.oriented).field("manifold", t.manifold).field("boundary_facets", t.boundary_facets);
  j.key("edge_degree").begin().field("min", t.min_edge_degree).field("mean", t.mean_edge_degree)
      .field("max", t.max_edge_degree).end();
  j.field("bytes_per_tet", device_bytes_per_tet(c)).field("has_param", c.has_param())
      .field("valid", v.ok).field("error", v.error);
}

void run_info(const FileArgs& a) {
  const TetComplex c = load_complex(a.file);
  const Validation v = validate(c);
  const Topology& t = v.topology;
  if (a.json) {
    JsonWriter j;
    j.begin().field("file", a.file).field("provenance", c.provenance);
    print_topology_json(j, c, v);
    j.end();
    std::cout << j.str() << "\n";
    return;
  }
  std::cout << a.file << ": " << c.provenance << "\n"
            << "  vertices " << t.vertices << ", edges " << t.edges << ", facets " << t.facets
            << ", tetrahedra " << t.tets << "\n"
            << "  Euler characteristic " << t.euler << "; " << (t.closed ? "closed" : "with boundary")
            << " (" << t.boundary_facets << " boundary facets); " << (t.orientable ? "orientable" : "non-orientable")
            << ", " << (t.oriented ? "consistently oriented" : "not consistently oriented") << "; "
            << (t.manifold ? "a 3-manifold" : "not a 3-manifold") << "\n"
            << "  edge degree min " << t.min_edge_degree << ", mean " << std::fixed << std::setprecision(3)
            << t.mean_edge_degree << ", max " << t.max_edge_degree << "\n"
            << "  device-resident " << std::setprecision(1) << device_bytes_per_tet(c) << " bytes per tetrahedron\n"
            << "  " << (v.ok ? "valid: every invariant holds" : "INVALID: " + v.error) << "\n";
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto a = std::make_shared<FileArgs>();
  CLI::App* cmd = app.add_subcommand("info", "Summarize a complex file (counts, topology, memory)");
  cmd->add_option("file", a->file, "complex file written by 'hyperslice mesh'")->required();
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] { run_info(*a); });
}

void add_validate_command(CLI::App& app) {
  auto a = std::make_shared<FileArgs>();
  CLI::App* cmd = app.add_subcommand("validate", "Check every invariant of a complex file; exit 1 on the first broken one");
  cmd->add_option("file", a->file, "complex file")->required();
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] {
    const TetComplex c = load_complex(a->file);
    const Validation v = validate(c);
    if (a->json) {
      JsonWriter j;
      j.begin().field("file", a->file).field("valid", v.ok).field("error", v.error)
          .field("tet", static_cast<std::int64_t>(v.tet)).field("facet", v.facet).end();
      std::cout << j.str() << "\n";
    } else if (v.ok) {
      std::cout << a->file << ": valid (" << v.topology.tets << " tetrahedra, closed "
                << (v.topology.closed ? "yes" : "no") << ", Euler characteristic " << v.topology.euler << ")\n";
    }
    if (!v.ok) throw std::runtime_error(a->file + ": invalid: " + v.error);
  });
}

}  // namespace hs::cli
