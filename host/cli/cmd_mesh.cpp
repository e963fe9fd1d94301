// hyperslice mesh: build a tet complex from a model and save it.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/options.h"
#include "files/error.h"
#include "jobs/mesh_job.h"
#include "meshing/description.h"

namespace hs::cli {

namespace {

struct MeshArgs {
  std::string model = "torus3";
  std::int64_t sites = 6500;
  int level = 3;
  std::uint64_t seed = 1;
  std::vector<std::string> params;
  std::string curvature = "max", density = "image", seams = "delaunay";
  int lattice = 0, relax = -1, slivers = -1;
  std::string triangulator;
  std::string output, vtu, vtu_projection = "xyz";
  bool no_compress = false;
  bool json = false, quiet = false;
};


void run_mesh(const MeshArgs& a) {
  MeshJob job;
  job.model = a.model;
  job.sites = a.sites;
  job.level = a.level;
  job.seed = a.seed;
  job.params = parse_params(a.params);
  job.curvature = a.curvature;
  job.lattice = a.lattice;
  job.density = a.density;
  job.seams = a.seams;
  job.relax = a.relax;
  job.slivers = a.slivers;
  job.triangulator = a.triangulator;
  job.output = a.output;
  job.vtu = a.vtu;
  job.vtu_projection = a.vtu_projection;
  job.compress = !a.no_compress;
  if (!a.quiet) job.progress = [](const std::string& line) { progress_line("mesh", line); };
  const MeshResult r = run_mesh_job(job);
  if (a.json) print_json(to_json(r));
  else std::cout << describe(r);
}

}  // namespace

void add_models_command(CLI::App& app) {
  auto folder = std::make_shared<std::string>(shipped_models_folder());
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("models", "List the built-in models and the shipped description files");
  cmd->add_option("--folder", *folder, "folder of description files")->capture_default_str();
  cmd->add_flag("--json", *json, "one JSON object");
  cmd->callback([folder, json] {
    const ModelList models = list_models(*folder);
    if (*json) print_json(to_json(models));
    else std::cout << describe(models);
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
  cmd->add_option("--density", a->density,
                  "where the sites go: image (spaced in phi's average metric so that every edge strays about as far "
                  "from phi(P)) or paper (by the curvature per unit volume of P, the paper's way)")
      ->capture_default_str()
      ->check(CLI::IsMember({"image", "paper"}));
  cmd->add_option("--seams", a->seams,
                  "identified faces of a box: delaunay (sites copied across them, one Delaunay triangulation of "
                  "the manifold) or constrained (each face pair triangulated first, glued after TetGen)")
      ->capture_default_str()
      ->check(CLI::IsMember({"delaunay", "constrained"}));
  cmd->add_option("--relax", a->relax,
                  "Lloyd iterations of the interior sites (-1: 4 for --density image, 1 above 50,000 sites, 0 for "
                  "paper; needs --seams delaunay)")
      ->capture_default_str()
      ->check(CLI::Range(-1, 100));
  cmd->add_option("--slivers", a->slivers,
                  "rounds of sliver removal: the sites of tetrahedra under 10 degrees in R^4 perturbed, kept where "
                  "they help (-1: 3, none above 50,000 sites; --seams delaunay)")
      ->capture_default_str()
      ->check(CLI::Range(-1, 100));
  cmd->add_option("--triangulator", a->triangulator,
                  "the library that triangulates the sites and their copies (--seams delaunay): cgal (the default, "
                  "on every thread) or tetgen (one thread); the same tetrahedra for sites in general position")
      ->check(CLI::IsMember({"cgal", "tetgen"}));
  cmd->add_option("-o,--output", a->output, "output complex file (.hsc)")->required();
  cmd->add_option("--vtu", a->vtu, "also write the tetrahedra as VTK XML UnstructuredGrid");
  cmd->add_flag("--no-compress", a->no_compress, "with --vtu: raw arrays (zlib-compressed by default, as ParaView saves)");
  cmd->add_option("--vtu-projection", a->vtu_projection,
                  "the .vtu's points from R^4: xyz (drop w), xyw, xzw, yzw, or stereographic (from the top of the "
                  "bounding sphere: a 3-sphere one to one)")
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "print one JSON object instead of the summary");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress on stderr");
  cmd->callback([a] { run_mesh(*a); });
}

}  // namespace hs::cli
