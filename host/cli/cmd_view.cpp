// hyperslice view: the interactive viewer.
#include <algorithm>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/graphics_options.h"
#include "cli/options.h"
#include "files/error.h"
#include "complex/complex_file.h"
#include "complex/trusted_file.h"
#include "viewer/viewer.h"

namespace hs::cli {

namespace {

struct ViewArgs {
  std::string file, normal = "0,0,0,1", camera, size = "1280x720", screenshot;
  Backend backend = Backend::Auto;
  double offset = 0.0;
  int frames = 0, samples = 0;
  bool quiet = false, crossings = false;
};

}  // namespace

void add_view_command(CLI::App& app) {
  auto a = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "Interactive viewer: move and turn the hyperplane, watch the section (needs a display)");
  cmd->add_option("file", a->file, "complex file")->required();
  add_revalidate_option(cmd);
  auto* off = cmd->add_option("--offset", a->offset, "start offset (default: the middle of the range)");
  cmd->add_option("--normal", a->normal, "start normal n1,n2,n3,n4")->capture_default_str();
  cmd->add_option("--camera", a->camera, "AZ,EL[,DIST]");
  cmd->add_option("--size", a->size, "window size WIDTHxHEIGHT")->capture_default_str();
  add_backend_option(cmd, a->backend);
  cmd->add_option("--frames", a->frames, "render this many frames, then exit (for scripts and tests)");
  cmd->add_option("--screenshot", a->screenshot, "PNG written after the last frame (with --frames)");
  cmd->add_option("--samples", a->samples, "multisampling of the window (0, 2, 4, ...)")->capture_default_str();
  cmd->add_flag("-q,--quiet", a->quiet, "no frame-time summary");
  cmd->add_flag("--crossings", a->crossings, "start with the self-intersection curves shown (key c toggles them)");
  cmd->callback([a, off] {
    ViewerOptions o;
    o.normal = parse_normal(a->normal);
    Hyperplane::make(o.normal, 0.0);
    o.offset = a->offset;
    o.offset_given = off->count() > 0;
    if (!a->camera.empty()) o.camera = parse_camera(a->camera);
    parse_size(a->size, o.width, o.height, 64);
    o.backend = a->backend;
    o.frames = a->frames;
    o.screenshot = a->screenshot;
    if (!o.screenshot.empty() && o.frames <= 0) throw ArgumentError("--screenshot needs --frames N");
    o.quiet = a->quiet;
    o.crossings = a->crossings;
    o.samples = std::max(0, std::min(a->samples, 16));
    const TrustedFile trusted = open_valid_complex(a->file, ComplexFile::Arrays::Engine);
    run_viewer(trusted.file, o);
  });
}

}  // namespace hs::cli
