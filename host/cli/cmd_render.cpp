// hyperslice render / demo: pictures of cross-sections, and the paper's Plates 1-8.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "arguments.h"
#include "commands.h"
#include "complex_io.h"
#include "engine/engine.h"
#include "json_writer.h"
#include "mesher.h"
#include "render/renderer.h"

namespace hs::cli {

namespace {

namespace fs = std::filesystem;

// One camera for a whole sweep: it frames the union of the sections' bounding boxes (a first
// pass of slices), or the complex's projection onto H's basis when every section is empty.
Camera framed_camera(const TetComplex& c, Engine& engine, const glm::dvec4& n, const std::vector<double>& offsets) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  Surface s;
  for (double d : offsets) {
    engine.slice(Hyperplane::make(n, d), s);
    for (const auto& p : s.position) {
      lo = glm::min(lo, glm::vec3(p));
      hi = glm::max(hi, glm::vec3(p));
    }
  }
  Camera cam;
  if (lo.x <= hi.x) cam.frame(lo, hi);
  else cam.frame_projection(c, Hyperplane::make(n, offsets[0]));
  return cam;
}

std::string fmt(double x, int digits = 2) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

// Two lines: the hyperplane, then what the section holds.
std::vector<std::string> caption(const glm::dvec4& n, double offset, const Surface& s, const SurfaceTopology& top,
                                 std::int64_t tets, const std::string& title = "") {
  std::ostringstream l1, o;
  const bool w_axis = n.x == 0 && n.y == 0 && n.z == 0;
  l1 << title << (title.empty() ? "" : "   ");
  if (w_axis) l1 << "W0 = " << fmt(offset);
  else l1 << "N = (" << fmt(n.x) << "," << fmt(n.y) << "," << fmt(n.z) << "," << fmt(n.w) << ")   D = " << fmt(offset);
  o << s.active_tets.size() << " OF " << tets << " TETS CUT   " << s.num_triangles() << " TRIANGLES";
  if (s.num_triangles() > 0)
    o << "   EULER " << top.euler << "   " << top.components << (top.components == 1 ? " COMPONENT" : " COMPONENTS");
  else
    o << "   EMPTY: THE HYPERPLANE MISSES THE MANIFOLD";
  return {l1.str(), o.str()};
}

// A picture of one section: the render, a caption along the bottom, the colour bar.
Image picture(Renderer& r, const Surface& s, const Camera& cam, const std::vector<std::string>& text, bool bar,
              bool wire) {
  Image img = r.render(s, cam, wire);
  const int scale = std::max(1, img.height / 360);
  for (std::size_t i = 0; i < text.size(); ++i)
    draw_text(img, 10 * scale, img.height - int(text.size() - i) * 11 * scale - 2 * scale, text[i], 0xFFE8E8E8u, scale);
  if (bar) draw_colour_bar(img);
  return img;
}

void ensure_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw FileError(dir, "cannot create the output folder: " + ec.message());
  if (::access(dir.c_str(), W_OK) != 0) throw FileError(dir, "the output folder is not writable");
}

bool have_ffmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

struct RenderArgs {
  std::string file, output, sweep, normal = "0,0,0,1", size = "960x720", camera, backend = "opencl";
  double offset = 0.0;
  bool no_bar = false, wireframe = false, quiet = false;
};

void run_render(const RenderArgs& a) {
  int w = 0, h = 0;
  parse_size(a.size, w, h);
  if (a.output.empty()) throw std::invalid_argument("render: -o OUT.png or -o DIR/ is required");
  const glm::dvec4 n = Hyperplane::parse_normal(a.normal);
  const std::vector<double> offsets = a.sweep.empty() ? std::vector<double>{a.offset} : parse_sweep(a.sweep);
  Hyperplane::make(n, offsets[0]);
  const bool to_dir = offsets.size() > 1 || a.output.back() == '/' || fs::is_directory(a.output);
  if (!to_dir && (a.output.size() < 4 || a.output.substr(a.output.size() - 4) != ".png"))
    throw std::invalid_argument("-o " + a.output + ": a single picture must end in .png (or give a folder, DIR/)");
  if (to_dir) ensure_dir(a.output);
  else ensure_dir(fs::path(a.output).parent_path().empty() ? "." : fs::path(a.output).parent_path().string());
  const TetComplex c = load_complex(a.file);
  EngineOptions o;
  o.backend = a.backend == "serial" ? Backend::Serial : Backend::OpenCL;
  if (a.backend != "serial" && a.backend != "opencl") throw std::invalid_argument("--backend must be opencl or serial");
  auto engine = make_engine(c, o);
  Renderer renderer(w, h);
  Camera cam = framed_camera(c, *engine, n, offsets);
  if (!a.camera.empty()) cam.parse(a.camera);
  Surface s;
  std::vector<Image> frames;
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const Hyperplane hp = Hyperplane::make(n, offsets[k]);
    engine->slice(hp, s);
    const SurfaceTopology top = analyze(s);
    Image img = picture(renderer, s, cam, caption(n, offsets[k], s, top, c.num_tets()), !a.no_bar, a.wireframe);
    std::string path = a.output;
    if (to_dir) {
      std::ostringstream name;
      name << (a.output.back() == '/' ? a.output : a.output + "/") << "frame_" << std::setw(4) << std::setfill('0') << k << ".png";
      path = name.str();
    }
    write_png(img, path);
    if (!a.quiet) std::cerr << "[render] " << k + 1 << "/" << offsets.size() << " offset " << offsets[k] << " -> " << path << std::endl;
    if (offsets.size() > 1) frames.push_back(std::move(img));
  }
  if (offsets.size() > 1) {
    const std::string dir = a.output.back() == '/' ? a.output : a.output + "/";
    write_png(contact_sheet(frames, std::min<int>(4, static_cast<int>(frames.size())), 2), dir + "sheet.png");
    if (!a.quiet) std::cerr << "[render] contact sheet -> " << dir << "sheet.png" << std::endl;
    if (have_ffmpeg()) {
      const std::string in = "'" + dir + "frame_%04d.png'";
      const int r1 = std::system(("ffmpeg -y -loglevel error -framerate 12 -i " + in + " -pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' '" + dir + "sweep.mp4'").c_str());
      const int r2 = std::system(("ffmpeg -y -loglevel error -framerate 12 -i " + in + " -vf 'scale=iw/2:-1' '" + dir + "sweep.gif'").c_str());
      if (!a.quiet) std::cerr << "[render] video: " << (r1 == 0 ? "sweep.mp4 " : "") << (r2 == 0 ? "sweep.gif" : "") << std::endl;
    } else if (!a.quiet) {
      std::cerr << "[render] ffmpeg not installed: no MP4 or GIF (apt-get install ffmpeg)" << std::endl;
    }
  }
}

struct DemoArgs {
  std::string output = "plates", size = "960x720", backend = "opencl", camera;
  std::int64_t sites = 6500;
  std::uint64_t seed = 1;
  bool quiet = false;
};

void run_demo(const DemoArgs& a) {
  int w = 0, h = 0;
  parse_size(a.size, w, h);
  ensure_dir(a.output);
  const std::string dir = a.output.back() == '/' ? a.output : a.output + "/";
  ProgressFn progress;
  if (!a.quiet) progress = [](const std::string& line) { std::cerr << "[demo] " << line << std::endl; };
  SiteOptions so;
  so.sites = a.sites;
  so.seed = a.seed;
  MeshReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const TetComplex c = mesh_model(make_torus3(), so, &report, progress);
  save_complex(c, dir + "torus3.hsc");
  const double mesh_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EngineOptions o;
  o.backend = a.backend == "serial" ? Backend::Serial : Backend::OpenCL;
  auto engine = make_engine(c, o);
  Renderer renderer(w, h);
  const glm::dvec4 n(0, 0, 0, 1);
  std::vector<double> w0s;
  for (int k = 0; k < 8; ++k) w0s.push_back(0.1 + 6.5 * k / 7.0);
  Camera cam = framed_camera(c, *engine, n, w0s);  // also warms up the kernels
  if (!a.camera.empty()) cam.parse(a.camera);
  struct Row {
    double w0, ms;
    std::size_t active, triangles;
    SurfaceTopology top;
  };
  std::vector<Row> rows;
  std::vector<Image> frames;
  Surface s;
  for (int k = 0; k < 8; ++k) {
    const double w0 = w0s[k];
    const Hyperplane hp = Hyperplane::make(n, w0);
    std::vector<double> ms;
    for (int r = 0; r < 5; ++r) {
      const auto s0 = std::chrono::steady_clock::now();
      engine->slice(hp, s);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0).count());
    }
    std::sort(ms.begin(), ms.end());
    const SurfaceTopology top = analyze(s);
    rows.push_back({w0, ms[2], s.active_tets.size(), s.num_triangles(), top});
    Image img = picture(renderer, s, cam, caption(n, w0, s, top, c.num_tets(), "PLATE " + std::to_string(k + 1)), true, false);
    write_png(img, dir + "plate_" + std::to_string(k + 1) + ".png");
    if (progress) progress("plate " + std::to_string(k + 1) + ": w0 = " + fmt(w0) + " -> " + dir + "plate_" + std::to_string(k + 1) + ".png");
    frames.push_back(std::move(img));
  }
  write_png(contact_sheet(frames, 4, 2), dir + "plates.png");
  // The table, beside the paper's figures (Section 6).
  std::ostringstream md;
  md << "# Plates 1-8: torus3 (a = 4, b = 2), " << a.sites << " sites, seed " << a.seed << "\n\n"
     << c.num_tets() << " tetrahedra over " << a.sites << " sites (the paper: 39,890 over 6,500); meshed in "
     << fmt(mesh_s) << " s; slices by " << engine->backend() << " on " << engine->device() << ", rendered by "
     << renderer.gl_renderer() << ".\n\n"
     << "| plate | w0 | tetrahedra cut | triangles | Euler characteristic | components | slice ms | the paper |\n"
     << "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const char* paper = k == 3 ? "7,075 cut, 18 cpu s (Personal IRIS)" : k == 7 ? "438 cut, about 1 cpu s" : "";
    md << "| " << k + 1 << " | " << fmt(r.w0) << " | " << r.active << " | " << r.triangles << " | " << r.top.euler
       << " | " << r.top.components << " | " << fmt(r.ms, 3) << " | " << paper << " |\n";
  }
  JsonWriter j;
  j.begin().field("model", c.provenance).field("tets", c.num_tets()).field("mesh_seconds", mesh_s)
      .field("backend", engine->backend()).field("device", engine->device()).field("renderer", renderer.gl_renderer());
  j.key("paper").begin().field("tets", static_cast<std::int64_t>(39890)).field("sites", static_cast<std::int64_t>(6500))
      .field("plate4_cut", static_cast<std::int64_t>(7075)).field("plate4_cpu_s", 18.0)
      .field("plate8_cut", static_cast<std::int64_t>(438)).field("plate8_cpu_s", 1.0).end();
  std::string plates = "[";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    JsonWriter p;
    p.begin().field("plate", static_cast<int>(k + 1)).field("offset", rows[k].w0)
        .field("active_tets", static_cast<std::int64_t>(rows[k].active))
        .field("triangles", static_cast<std::int64_t>(rows[k].triangles)).field("euler", rows[k].top.euler)
        .field("components", rows[k].top.components).field("ms", rows[k].ms).end();
    plates += (k ? "," : "") + p.str();
  }
  j.key("plates").raw_value(plates + "]").end();
  const std::string json = j.str();
  write_file_atomically(dir + "plates.md", [&](std::ostream& f) { f << md.str(); });
  write_file_atomically(dir + "plates.json", [&](std::ostream& f) { f << json << "\n"; });
  std::cout << md.str() << "\nPictures: " << dir << "plate_1.png .. plate_8.png, contact sheet " << dir
            << "plates.png; table " << dir << "plates.md, " << dir << "plates.json\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render cross-sections to PNG (headless OpenGL); a sweep also gives a contact sheet and video");
  cmd->add_option("file", a->file, "complex file")->required();
  auto* off = cmd->add_option("--offset", a->offset, "offset d of the hyperplane n.x = d")->capture_default_str();
  cmd->add_option("--sweep", a->sweep, "A:B:COUNT offsets (frames into the folder given by -o)")->excludes(off);
  cmd->add_option("--normal", a->normal, "normal n1,n2,n3,n4")->capture_default_str();
  cmd->add_option("--size", a->size, "picture size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--camera", a->camera, "AZ,EL[,DIST]: azimuth and elevation in degrees, distance (default: framed)");
  cmd->add_option("--backend", a->backend, "opencl or serial")->capture_default_str();
  cmd->add_option("-o,--output", a->output, "OUT.png for one section, DIR/ for a sweep")->required();
  cmd->add_flag("--no-colour-bar", a->no_bar, "leave out the colour bar");
  cmd->add_flag("--wireframe", a->wireframe, "draw the triangle edges too");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress on stderr");
  cmd->callback([a] { run_render(*a); });
}

void add_demo_command(CLI::App& app) {
  auto a = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "The paper's Plates 1-8: mesh torus3, slice at w0 = 0.1 .. 6.6, render, tabulate");
  cmd->add_option("-o,--output", a->output, "output folder")->capture_default_str();
  cmd->add_option("--sites", a->sites, "sites of the mesh (the paper: 6,500)")->capture_default_str()->check(CLI::Range(100, 10000000));
  cmd->add_option("--seed", a->seed, "random seed")->capture_default_str();
  cmd->add_option("--size", a->size, "picture size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--camera", a->camera, "AZ,EL[,DIST] (default: framed)");
  cmd->add_option("--backend", a->backend, "opencl or serial")->capture_default_str();
  cmd->add_flag("-q,--quiet", a->quiet, "no progress on stderr");
  cmd->callback([a] { run_demo(*a); });
}

}  // namespace hs::cli
