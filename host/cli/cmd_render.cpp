// hyperslice render / demo: pictures of cross-sections (render/render_sweep.h), and the
// paper's Plates 1-8 (demo/plates.h).
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/graphics_options.h"
#include "cli/options.h"
#include "complex/complex_file.h"
#include "demo/plates.h"
#include "files/error.h"
#include "jobs/slice_job.h"
#include "render/render_sweep.h"

namespace hs::cli {

namespace {


struct RenderArgs {
  std::string file, output, sweep, isovalues, normal = "0,0,0,1", size = "960x720", camera;
  double offset = 0.0;
  Backend backend = Backend::Auto;
  bool no_bar = false, wireframe = false, quiet = false, crossings = false;
};

void run_render(const RenderArgs& a) {
  RenderJob job;
  parse_size(a.size, job.width, job.height);
  if (a.output.empty()) throw ArgumentError("render: -o OUT.png or -o DIR/ is required");
  job.normal = parse_normal(a.normal);
  job.offsets = requested_offsets(a.offset, a.sweep, a.isovalues, job.normal);
  Hyperplane::make(job.normal, job.offsets[0]);
  if (!a.camera.empty()) job.camera = parse_camera(a.camera);
  set_render_output(job, a.output);
  check_render_outputs(job);  // before the complex is loaded
  job.backend = a.backend;
  job.colour_bar = !a.no_bar;
  job.wireframe = a.wireframe;
  job.crossings = a.crossings;
  if (!a.quiet) job.progress = [](const std::string& line) { progress_line("render", line); };
  const TetComplex c = load_valid_complex(a.file);
  if (!a.isovalues.empty()) job.offsets = isovalue_offsets(c, a.file, job.offsets);
  render_sections(c, job);
}

struct DemoArgs {
  std::string size = "960x720", camera;
  PlatesOptions plates;
  bool quiet = false;
};

void run_demo(DemoArgs a) {
  parse_size(a.size, a.plates.width, a.plates.height);
  if (!a.camera.empty()) a.plates.camera = parse_camera(a.camera);
  if (!a.quiet) a.plates.progress = [](const std::string& line) { progress_line("demo", line); };
  const PlatesResult r = run_plates(a.plates);
  const std::string& dir = r.folder;
  std::cout << r.markdown << "\nPictures: " << dir << "plate_1.png .. plate_8.png, contact sheet " << dir
            << "plates.png; table " << dir << "plates.md, " << dir << "plates.json\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render cross-sections to PNG (headless OpenGL); a sweep also gives a contact sheet and video");
  cmd->add_option("file", a->file, "complex file")->required();
  add_revalidate_option(cmd);
  auto* off = cmd->add_option("--offset", a->offset, "offset d of the hyperplane n.x = d")->capture_default_str();
  cmd->add_option("--sweep", a->sweep, "A:B:COUNT offsets (frames into the folder given by -o)")->excludes(off);
  cmd->add_option("--isovalues", a->isovalues, "A:B:COUNT field values on a field's graph (hyperslice import --field)")
      ->excludes(off)
      ->excludes("--sweep");
  cmd->add_option("--normal", a->normal, "normal n1,n2,n3,n4")->capture_default_str();
  cmd->add_option("--size", a->size, "picture size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--camera", a->camera, "AZ,EL[,DIST]: azimuth and elevation in degrees, distance (default: framed)");
  add_backend_option(cmd, a->backend);
  cmd->add_option("-o,--output", a->output, "OUT.png for one section, DIR/ for a sweep")->required();
  cmd->add_flag("--no-colour-bar", a->no_bar, "leave out the colour bar");
  cmd->add_flag("--wireframe", a->wireframe, "draw the triangle edges too");
  cmd->add_flag("--crossings", a->crossings,
                "run the self-check once and draw where each section crosses itself (white curves)");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress on stderr");
  cmd->callback([a] { run_render(*a); });
}

void add_demo_command(CLI::App& app) {
  auto a = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "The paper's Plates 1-8: mesh torus3, slice at w0 = 0.1 .. 6.6, render, tabulate");
  cmd->add_option("-o,--output", a->plates.output, "output folder")->capture_default_str();
  cmd->add_option("--sites", a->plates.sites, "sites of the mesh (the paper: 6,500)")
      ->capture_default_str()
      ->check(CLI::Range(100, 10000000));
  cmd->add_option("--seed", a->plates.seed, "random seed")->capture_default_str();
  cmd->add_option("--size", a->size, "picture size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--camera", a->camera, "AZ,EL[,DIST] (default: framed)");
  add_backend_option(cmd, a->plates.backend);
  cmd->add_flag("-q,--quiet", a->quiet, "no progress on stderr");
  cmd->callback([a] { run_demo(*a); });
}

}  // namespace hs::cli
