// hyperslice slice: cut a complex by hyperplanes, report the sections, write surfaces.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "arguments.h"
#include "commands.h"
#include "complex_io.h"
#include "engine/engine.h"
#include "io/surface_writers.h"
#include "json_writer.h"

namespace hs::cli {

namespace {

struct SliceArgs {
  std::string file, output, sweep, normal = "0,0,0,1", backend = "opencl", device, hue = "routed";
  double offset = 0.0;
  bool json = false, stages = false;
  int repeat = 1;
};

std::string numbered(const std::string& path, std::size_t k, std::size_t count) {
  if (count == 1) return path;
  const auto dot = path.find_last_of('.');
  std::ostringstream s;
  s << path.substr(0, dot) << '_' << std::setw(4) << std::setfill('0') << k << path.substr(dot);
  return s.str();
}

void run_slice(const SliceArgs& a) {
  if (a.device == "list") {
    const auto devices = list_opencl_devices();
    if (devices.empty()) std::cout << "no OpenCL platform or device found\n";
    for (const auto& d : devices) std::cout << d << "\n";
    return;
  }
  if (a.file.empty()) throw std::invalid_argument("slice: a complex FILE is required");
  if (a.repeat < 1) throw std::invalid_argument("--repeat must be at least 1");
  EngineOptions o;
  if (a.backend == "serial") o.backend = Backend::Serial;
  else if (a.backend != "opencl") throw std::invalid_argument("--backend must be opencl or serial, got '" + a.backend + "'");
  o.profile = a.stages;
  if (a.hue == "vertex") o.hue = HueMode::Vertex;
  else if (a.hue != "routed") throw std::invalid_argument("--hue must be routed or vertex, got '" + a.hue + "'");
  if (!a.device.empty()) {
    std::size_t used = 0;
    try {
      o.device = std::stoi(a.device, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != a.device.size() || o.device < 0) throw std::invalid_argument("--device must be an index or 'list'");
  }
  if (!a.output.empty()) check_surface_path(a.output);
  const glm::dvec4 normal = Hyperplane::parse_normal(a.normal);
  const std::vector<double> offsets = a.sweep.empty() ? std::vector<double>{a.offset} : parse_sweep(a.sweep);
  Hyperplane::make(normal, offsets[0]);  // refuses a zero normal before any work
  const TetComplex c = load_complex(a.file);
  std::unique_ptr<Engine> engine = make_engine(c, o);
  Surface s;
  // One slice before timing: PoCL compiles each kernel's work-group function on first use.
  engine->slice(Hyperplane::make(normal, offsets[0]), s);
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const Hyperplane h = Hyperplane::make(normal, offsets[k]);
    std::vector<double> ms;
    for (int r = 0; r < a.repeat; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      engine->slice(h, s);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2];
    const SurfaceTopology top = analyze(s);
    if (!a.output.empty()) write_surface(s, numbered(a.output, k, offsets.size()));
    if (a.json) {
      JsonWriter j;
      j.begin().field("offset", offsets[k]).field("normal", a.normal).field("tets", c.num_tets())
          .field("active_tets", static_cast<std::int64_t>(s.active_tets.size()))
          .field("triangles", static_cast<std::int64_t>(s.num_triangles()))
          .field("vertices", static_cast<std::int64_t>(s.num_vertices())).field("euler", top.euler)
          .field("components", top.components).field("watertight", top.watertight).field("oriented", top.oriented)
          .field("backend", engine->backend()).field("device", engine->device()).field("ms", median)
          .field("ms_min", ms.front()).field("repeat", a.repeat);
      if (a.stages) {
        j.key("stages_ms").begin();
        for (const auto& st : merge_stages(engine->last_stages())) j.field(st.name, st.ms);
        j.end();
      }
      j.end();
      std::cout << j.str() << "\n";
    } else {
      std::cout << "offset " << offsets[k] << ": " << s.active_tets.size() << " of " << c.num_tets()
                << " tetrahedra cut, " << s.num_triangles() << " triangles, " << s.num_vertices()
                << " vertices; Euler characteristic " << top.euler << ", " << top.components << " components, "
                << (top.watertight ? "watertight" : "not watertight") << ", "
                << (top.oriented ? "oriented" : "not oriented") << "; " << std::fixed << std::setprecision(3)
                << median << " ms (" << engine->backend() << ")\n" << std::defaultfloat;
    }
  }
}

}  // namespace

void add_slice_command(CLI::App& app) {
  auto a = std::make_shared<SliceArgs>();
  CLI::App* cmd = app.add_subcommand("slice", "Cut a complex by the hyperplane n.x = d and report or write the section");
  cmd->add_option("file", a->file, "complex file written by 'hyperslice mesh'");
  auto* off = cmd->add_option("--offset", a->offset, "offset d of the hyperplane n.x = d")->capture_default_str();
  cmd->add_option("--sweep", a->sweep, "A:B:COUNT: COUNT offsets from A to B (inclusive)")->excludes(off);
  cmd->add_option("--normal", a->normal, "normal n1,n2,n3,n4 (normalized)")->capture_default_str();
  cmd->add_option("--backend", a->backend, "opencl (PoCL on the CPU by default) or serial")->capture_default_str();
  cmd->add_option("--device", a->device, "OpenCL device index, or 'list' to list them");
  cmd->add_option("--hue", a->hue, "routed (4-normals gathered around the edge) or vertex (the paper's)")
      ->capture_default_str();
  cmd->add_option("-o,--output", a->output, "write the section: .ply, .obj or .vtp (numbered for a sweep)");
  cmd->add_flag("--json", a->json, "one JSON object per offset");
  cmd->add_option("--repeat", a->repeat, "slices per offset; ms is their median")->capture_default_str();
  cmd->add_flag("--stages", a->stages, "with --json: per-stage milliseconds of the last slice (profiling on)");
  cmd->callback([a] { run_slice(*a); });
}

}  // namespace hs::cli
