// hyperslice import: a tetrahedral mesh with point fields (VTK, Gmsh) into a complex.
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/options.h"
#include "files/error.h"
#include "import/gmsh_part.h"
#include "jobs/import_job.h"
#include "perf/timing.h"

namespace hs::cli {

namespace {

struct ImportArgs {
  std::string file, output, vtu, field, position4, vtu_projection = "xyz";
  bool no_compress = false;
  double field_scale = 1.0;
  bool json = false, quiet = false;
};

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (true) {
    const auto comma = text.find(',', at);
    out.push_back(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (out.back().empty()) throw ArgumentError("--position4 '" + text + "': an empty array name");
    if (comma == std::string::npos) return out;
    at = comma + 1;
  }
}

void run_import(const ImportArgs& a) {
  ImportJob job;
  job.file = a.file;
  job.output = a.output;
  job.vtu = a.vtu;
  job.vtu_projection = a.vtu_projection;
  job.compress = !a.no_compress;
  job.options.field = a.field;
  job.options.field_scale = a.field_scale;
  if (!a.position4.empty()) job.options.position4 = split_names(a.position4);
  if (!a.quiet) job.progress = [](const std::string& line) { progress_line("import", line); };
  const ImportResult r = run_import_job(job);
  if (a.json) {
    print_json(to_json(r));
    return;
  }
  if (!r.warning.empty()) std::cerr << "import: warning: " << r.warning << "\n";
  std::cout << describe(r);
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
  cmd->add_flag("--no-compress", a->no_compress, "with --vtu: raw arrays (zlib-compressed by default, as ParaView saves)");
  cmd->add_option("--vtu-projection", a->vtu_projection,
                  "the .vtu's points from R^4: xyz (drop w), xyw, xzw, yzw, or stereographic")
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "print one JSON object instead of the summary");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress on stderr");
  cmd->callback([a] { run_import(*a); });
}

}  // namespace hs::cli
