// hyperslice slice: cut a complex by hyperplanes, report the sections, write surfaces.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/options.h"
#include "complex/complex_file.h"
#include "files/atomic_file.h"
#include "engine/engine.h"
#include "io/surface_writers.h"
#include "topology/selfcheck.h"
#include "perf/timing.h"

namespace hs::cli {

namespace {

struct SliceArgs {
  std::string file, output, sweep, isovalues, normal = "0,0,0,1", device;
  double offset = 0.0;
  EngineOptions engine;
  bool json = false;
  int repeat = 1;
  bool crossings = false;     // run the self-check and cut its double points with each section
  double near_miss = kNearMissFactor;  // flag components closer than this many local mesh sizes
};

// PATH for one section; PATH's stem with _NNNN for the k-th of a sweep.
std::string numbered(const std::string& path, std::size_t k, std::size_t count) {
  if (count == 1) return path;
  const auto dot = path.find_last_of('.');
  std::ostringstream s;
  s << path.substr(0, dot) << '_' << std::setw(4) << std::setfill('0') << k << path.substr(dot);
  return s.str();
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

int parse_device(const std::string& text) {
  std::size_t used = 0;
  int index = -1;
  try {
    index = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || index < 0) throw std::invalid_argument("--device must be an index or 'list'");
  return index;
}

nlohmann::ordered_json stages_json(const std::vector<StageTime>& stages) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& st : merge_stages(stages)) j[st.name] = st.ms;
  return j;
}

void run_slice(SliceArgs a) {
  if (a.device == "list") {
    const auto devices = list_opencl_devices();
    if (devices.empty()) std::cout << "no OpenCL platform or device found\n";
    for (const auto& d : devices) std::cout << d << "\n";
    return;
  }
  if (a.file.empty()) throw std::invalid_argument("slice: a complex FILE is required");
  if (a.repeat < 1) throw std::invalid_argument("--repeat must be at least 1");
  if (!a.device.empty()) a.engine.device = parse_device(a.device);
  const glm::dvec4 normal = parse_normal(a.normal);
  const bool graph_normal = normal == glm::dvec4(0, 0, 0, 1);
  std::vector<double> offsets = requested_offsets(a.offset, a.sweep, a.isovalues, normal);
  // Every output is checked before any work (loading included); a sweep's files land together
  // at the end, or none of them.
  std::vector<std::string> paths;
  if (!a.output.empty())
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      paths.push_back(numbered(a.output, k, offsets.size()));
      check_surface_path(paths.back());
    }
  // A VTP sweep also gets a ParaView collection, OUT.pvd, timed by offset (or isovalue).
  const std::string pvd = paths.size() > 1 && ends_with(a.output, ".vtp") ? a.output.substr(0, a.output.size() - 4) + ".pvd" : "";
  if (!pvd.empty()) check_output_path(pvd);
  std::vector<TimeStep> steps;
  const TetComplex c = load_valid_complex(a.file);
  if (!a.isovalues.empty()) offsets = isovalue_offsets(c, a.file, offsets);
  for (double d : offsets) Hyperplane::make(normal, d);  // refuses a bad hyperplane before slicing
  OutputSet outputs;
  std::unique_ptr<Engine> engine = make_engine(c, a.engine);
  // The double points once, for every section of the run.
  std::optional<SelfCheck> check;
  if (a.crossings) check = run_selfcheck(*engine);
  Surface s;
  // One slice before timing: PoCL compiles each kernel's work-group function on first use.
  engine->slice(Hyperplane::make(normal, offsets[0]), s);
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const Hyperplane h = Hyperplane::make(normal, offsets[k]);
    const Timing t = time_repeated(a.repeat, [&] { engine->slice(h, s); });
    const SurfaceTopology top = analyze(s);
    CrossingCurves crossing;
    std::vector<NearMiss> near;
    if (check) {
      crossing = section_crossings(check->surface, h);
      near = find_near_misses(s, a.near_miss, &crossing);
    }
    const bool isosurface = c.is_graph() && graph_normal;
    const double isovalue = offsets[k] / c.field_scale;
    if (!paths.empty()) {
      SectionLabels labels;
      labels.texts.push_back({"complex", c.provenance});
      labels.texts.push_back({"normal", a.normal});
      labels.numbers.push_back({"offset", offsets[k]});
      // The hyperplane in full (the section's x, y, z are along e1, e2, e3) and the counts.
      const auto vec = [](const glm::vec4& v) {
        std::ostringstream text;
        text.precision(9);
        text << v.x << "," << v.y << "," << v.z << "," << v.w;
        return text.str();
      };
      labels.texts.push_back({"unit_normal", vec(h.normal)});
      labels.texts.push_back({"e1", vec(h.e1)});
      labels.texts.push_back({"e2", vec(h.e2)});
      labels.texts.push_back({"e3", vec(h.e3)});
      labels.numbers.push_back({"triangles", double(s.num_triangles())});
      labels.numbers.push_back({"vertices", double(s.num_vertices())});
      labels.numbers.push_back({"euler", double(top.euler)});
      labels.numbers.push_back({"components", double(top.components)});
      if (isosurface) {
        labels.texts.push_back({"field", c.field_name});
        labels.numbers.push_back({"isovalue", isovalue});
      }
      if (check) {
        labels.numbers.push_back({"self_intersection_curves", double(crossing.curves)});
        labels.numbers.push_back({"self_intersection_length", crossing.length});
        labels.numbers.push_back({"near_misses", double(near.size())});
      }
      write_surface(s, paths[k], &outputs, labels, check ? &crossing.lines : nullptr);
      if (!pvd.empty())
        steps.push_back({isosurface ? isovalue : offsets[k], std::filesystem::path(paths[k]).filename().string()});
    }
    if (a.json) {
      nlohmann::ordered_json j;
      j["offset"] = offsets[k];
      j["normal"] = a.normal;
      if (isosurface) {
        j["field"] = c.field_name;
        j["isovalue"] = isovalue;
      }
      j["tets"] = c.num_tets();
      j["active_tets"] = s.active_tets.size();
      j["triangles"] = s.num_triangles();
      j["vertices"] = s.num_vertices();
      j["euler"] = top.euler;
      j["components"] = top.components;
      j["watertight"] = top.watertight;
      j["boundary_edges"] = top.boundary_edges;
      j["boundary_curves"] = top.boundary_curves;
      j["oriented"] = top.oriented;
      j["orientable"] = top.orientable;
      j["backend"] = engine->backend();
      j["device"] = engine->device();
      j["ms"] = t.median_ms;
      j["ms_min"] = t.min_ms;
      j["repeat"] = a.repeat;
      if (check) {
        j["embedded"] = check->embedded();
        j["self_intersection"] = {{"curves", crossing.curves},
                                  {"closed", crossing.closed},
                                  {"length", crossing.length},
                                  {"segments", crossing.lines.num_segments()},
                                  {"curve_lengths", crossing.curve_length}};
        nlohmann::ordered_json places = nlohmann::ordered_json::array();
        for (const NearMiss& m : near)
          places.push_back({{"position", {m.position.x, m.position.y, m.position.z}},
                            {"distance", m.distance},
                            {"mesh_size", m.mesh_size},
                            {"components", {m.component_a, m.component_b}}});
        j["near_misses"] = {{"count", near.size()}, {"factor", a.near_miss}, {"places", places}};
      }
      if (a.engine.profile) j["stages_ms"] = stages_json(engine->last_stages());
      print_json(j);
    } else {
      std::cout << (isosurface ? c.field_name + " = " + [&] {
        std::ostringstream v;
        v << isovalue;
        return v.str();
      }() + " (offset " : "offset ") << offsets[k] << (isosurface ? ")" : "") << ": " << s.active_tets.size() << " of " << c.num_tets()
                << " tetrahedra cut, " << s.num_triangles() << " triangles, " << s.num_vertices()
                << " vertices; Euler characteristic " << top.euler << ", " << top.components << " components, "
                << (top.watertight ? "watertight"
                    : top.manifold ? "with " + std::to_string(top.boundary_curves) + " boundary curves"
                                   : "not watertight") << ", "
                << (top.oriented ? "oriented" : top.orientable ? "orientable" : "non-orientable") << "; " << std::fixed << std::setprecision(3)
                << t.median_ms << " ms (" << engine->backend() << ")\n" << std::defaultfloat;
      if (check)
        std::cout << "  " << (check->embedded() ? "the complex is embedded: no self-intersection"
                                                : "crosses itself along " + std::to_string(crossing.curves) + " curves (" +
                                                      std::to_string(crossing.closed) + " closed), length " +
                                                      std::to_string(crossing.length))
                  << "; " << near.size() << " near misses (components within " << a.near_miss << " mesh sizes)\n";
    }
  }
  if (!pvd.empty()) write_pvd(steps, pvd, &outputs);
  outputs.commit();
}

}  // namespace

void add_slice_command(CLI::App& app) {
  auto a = std::make_shared<SliceArgs>();
  CLI::App* cmd = app.add_subcommand("slice", "Cut a complex by the hyperplane n.x = d and report or write the section");
  cmd->add_option("file", a->file, "complex file written by 'hyperslice mesh'");
  auto* off = cmd->add_option("--offset", a->offset, "offset d of the hyperplane n.x = d")->capture_default_str();
  cmd->add_option("--sweep", a->sweep, "A:B:COUNT: COUNT offsets from A to B (inclusive); JSON Lines with --json")
      ->excludes(off);
  cmd->add_option("--isovalues", a->isovalues,
                  "A:B:COUNT on a field's graph (hyperslice import --field): the isosurfaces F = A .. B, offsets K A .. K B")
      ->excludes(off)
      ->excludes("--sweep");
  cmd->add_option("--normal", a->normal, "normal n1,n2,n3,n4 (normalized)")->capture_default_str();
  add_backend_option(cmd, a->engine.backend);
  cmd->add_option("--device", a->device, "OpenCL device index, or 'list' to list them");
  add_hue_option(cmd, a->engine.hue);
  cmd->add_option("-o,--output", a->output, "write the section: .ply, .obj or .vtp (numbered for a sweep)");
  cmd->add_flag("--json", a->json, "one JSON object per offset");
  cmd->add_flag("--crossings", a->crossings,
                "run the self-check once and report, and write as lines, the curves where each section crosses itself");
  cmd->add_option("--near-miss", a->near_miss,
                  "with --crossings: flag places where two components come within this many local mesh sizes")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--repeat", a->repeat, "slices per offset; ms is their median")->capture_default_str();
  cmd->add_flag("--stages", a->engine.profile, "with --json: per-stage milliseconds of the last slice (profiling on)");
  cmd->callback([a] { run_slice(*a); });
}

}  // namespace hs::cli
