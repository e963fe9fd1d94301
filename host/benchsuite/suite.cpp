#include "benchsuite/suite.h"

#include "benchsuite/suite_internal.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "files/child_process.h"
#include "complex/complex_file.h"
#include "complex/trusted_file.h"
#include "complex/vtu_export.h"
#include "engine/resident.h"
#include "meshing/mesher.h"
#include "perf/memory.h"
#include "perf/timing.h"

namespace hs::bench {

namespace fs = std::filesystem;

Record measure(Engine& e, const TetComplex& c, const MeshSpec& m, const PlaneSpec& p, int repeat, double bandwidth,
               int threads) {
  const Hyperplane h = Hyperplane::make(p.normal, p.offset);
  Surface s;
  e.slice(h, s);  // warm-up: PoCL compiles each kernel's work-group function on first use
  const Timing t = time_repeated(repeat, [&] { e.slice(h, s); });
  Record r;
  r.sites = m.sites;
  r.tets = c.num_tets();
  r.vertices = c.num_vertices();
  r.active = static_cast<std::int64_t>(s.active_tets.size());
  r.triangles = static_cast<std::int64_t>(s.num_triangles());
  r.plane = p.name;
  r.backend = e.backend();
  r.device = e.device();
  r.threads = threads;
  r.median_ms = t.median_ms;
  r.min_ms = t.min_ms;
  r.max_ms = t.max_ms;
  r.bytes_per_tet = device_bytes_per_tet(c);
  r.bandwidth_gb_s = bandwidth * 1e-9;
  r.floor_ms = 1e3 * r.bytes_per_tet * double(r.tets) / bandwidth;
  r.read_bytes = slice_bytes_read(e.last_traffic());
  r.read_floor_ms = 1e3 * r.read_bytes / bandwidth;
  r.peak_mib = peak_rss_mib();
  return r;
}

namespace {

// Per-stage times: the minimum over five profiled slices (after a warm-up).
}  // namespace

std::vector<StageTime> stages_of(const TetComplex& c, Backend b, const PlaneSpec& p) {
  EngineOptions o;
  o.backend = b;
  o.profile = true;
  auto e = make_engine(c, o);
  Surface s;
  const Hyperplane h = Hyperplane::make(p.normal, p.offset);
  e->slice(h, s);
  std::vector<StageTime> best;
  for (int r = 0; r < 5; ++r) {
    e->slice(h, s);
    const std::vector<StageTime> m = merge_stages(e->last_stages());
    if (best.empty()) best = m;
    else
      for (std::size_t k = 0; k < best.size() && k < m.size(); ++k) best[k].ms = std::min(best[k].ms, m[k].ms);
  }
  return best;
}

namespace {

// The OpenCL records of a child process with `threads` PoCL threads (PoCL reads
// POCL_MAX_PTHREAD_COUNT once, at start-up), one JSON object per line.
std::vector<Record> run_child(const SuiteOptions& o, int threads) {
  ChildSpec spec;
  spec.program = o.executable;
  spec.env = {"POCL_MAX_PTHREAD_COUNT=" + std::to_string(threads)};
  spec.args = {"bench", "--child-threads", std::to_string(threads), "--cache", o.cache, "--repeat", std::to_string(o.repeat)};
  if (o.quick) spec.args.push_back("--quick");
  spec.capture_stdout = true;
  spec.stderr_path = "-";
  const ChildResult r = run_child(spec);
  if (!r.ok()) throw std::runtime_error("bench: the thread-scaling child with " + std::to_string(threads) +
                                        " thread(s) failed (" + r.describe(0) + ")");
  const std::string& out = r.out;
  return records_from_json_lines(out, "the thread-scaling child's output");
}

}  // namespace

std::vector<Record> records_from_json_lines(const std::string& text, const std::string& source) {
  std::vector<Record> records;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      // The slice records; other figures (sweeps, latency, targets) carry a "record" key.
      if (!j.contains("record")) records.push_back(record_from_json(j));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error("bench: cannot read a record of " + source + ": " + std::string(e.what()));
    }
  }
  return records;
}

nlohmann::ordered_json to_json(const Record& r) {
  nlohmann::ordered_json j;
  j["sites"] = r.sites;
  j["mesh"] = r.mesh;
  j["tets"] = r.tets;
  j["vertices"] = r.vertices;
  j["plane"] = r.plane;
  j["active_tets"] = r.active;
  j["triangles"] = r.triangles;
  j["backend"] = r.backend;
  j["device"] = r.device;
  j["threads"] = r.threads;
  j["ms"] = r.median_ms;
  j["ms_min"] = r.min_ms;
  j["ms_max"] = r.max_ms;
  j["mtets_per_s"] = double(r.tets) / (r.median_ms * 1e3);
  j["triangles_per_s"] = double(r.triangles) / (r.median_ms * 1e-3);
  j["bytes_per_tet"] = r.bytes_per_tet;
  j["bandwidth_gb_s"] = r.bandwidth_gb_s;
  j["floor_ms"] = r.floor_ms;
  j["ratio_to_floor"] = r.median_ms / r.floor_ms;
  j["read_bytes"] = r.read_bytes;
  j["read_floor_ms"] = r.read_floor_ms;
  j["ratio_to_read_floor"] = r.read_floor_ms > 0 ? r.median_ms / r.read_floor_ms : 0.0;
  j["peak_mib"] = r.peak_mib;
  if (r.ratio_to_serial > 0) j["speedup_vs_serial"] = r.ratio_to_serial;
  if (r.ratio_to_vtk > 0) j["speedup_vs_vtk"] = r.ratio_to_vtk;
  if (r.ratio_to_vtk_tree > 0) j["speedup_vs_vtk_tree"] = r.ratio_to_vtk_tree;
  if (r.index_build_ms > 0) j["index_build_ms"] = r.index_build_ms;
  nlohmann::ordered_json stages = nlohmann::ordered_json::object();
  for (const auto& s : r.stages) stages[s.name] = s.ms;
  j["stages_ms"] = stages;
  return j;
}

Record record_from_json(const nlohmann::json& j) {
  Record r;
  r.sites = j.at("sites").get<std::int64_t>();
  if (j.contains("mesh")) r.mesh = j.at("mesh").get<std::string>();
  r.tets = j.at("tets").get<std::int64_t>();
  r.vertices = j.at("vertices").get<std::int64_t>();
  r.plane = j.at("plane").get<std::string>();
  r.active = j.at("active_tets").get<std::int64_t>();
  r.triangles = j.at("triangles").get<std::int64_t>();
  r.backend = j.at("backend").get<std::string>();
  r.device = j.at("device").get<std::string>();
  r.threads = j.at("threads").get<int>();
  r.median_ms = j.at("ms").get<double>();
  r.min_ms = j.at("ms_min").get<double>();
  r.max_ms = j.at("ms_max").get<double>();
  r.bytes_per_tet = j.at("bytes_per_tet").get<double>();
  r.bandwidth_gb_s = j.at("bandwidth_gb_s").get<double>();
  r.floor_ms = j.at("floor_ms").get<double>();
  r.read_bytes = j.at("read_bytes").get<double>();
  r.read_floor_ms = j.at("read_floor_ms").get<double>();
  r.peak_mib = j.at("peak_mib").get<double>();
  if (j.contains("speedup_vs_serial")) r.ratio_to_serial = j.at("speedup_vs_serial").get<double>();
  if (j.contains("speedup_vs_vtk")) r.ratio_to_vtk = j.at("speedup_vs_vtk").get<double>();
  if (j.contains("speedup_vs_vtk_tree")) r.ratio_to_vtk_tree = j.at("speedup_vs_vtk_tree").get<double>();
  if (j.contains("index_build_ms")) r.index_build_ms = j.at("index_build_ms").get<double>();
  for (const auto& [name, ms] : j.at("stages_ms").items()) r.stages.push_back({name, ms.get<double>()});
  return r;
}

std::string cached_mesh_path(const std::string& dir, const MeshSpec& m) {
  return dir + "/torus3_" + std::to_string(m.sites) + "_seed" + std::to_string(m.seed) + ".hsc";
}

TetComplex cached_mesh(const std::string& dir, const MeshSpec& m,
                       const std::function<void(const std::string&)>& progress) {
  const std::string path = cached_mesh_path(dir, m);
  SiteOptions o;
  o.sites = m.sites;
  o.seed = m.seed;
  const Model model = make_torus3();
  if (fs::exists(path)) {
    try {
      const TrustedFile t = open_valid_complex(path);
      // A mesh of another method (an older mesher's) is stale: its provenance says so.
      if (t.file.provenance() == mesh_provenance(model, o)) {
        TetComplex cached = t.file.to_complex();
        // The user's figures read the file in the current format.
        if (t.file.version_read() != kComplexFileVersion) save_complex(cached, path);
        return cached;
      }
    } catch (const FileError&) {
      // a damaged cache entry: mesh again
    }
  }
  if (progress) progress("meshing torus3 with " + std::to_string(m.sites) + " sites (cached in " + path + ")");
  TetComplex c = mesh_model(model, o);
  fs::create_directories(dir);
  save_complex(c, path);
  return c;
}

double read_bandwidth(bool quick, unsigned threads) {
  const std::size_t n = (quick ? 64u : 256u) << 17;  // doubles
  const unsigned k = std::max(1u, threads);
  std::vector<double> a(n, 1.0);
  double best = 0.0;
  for (int pass = 0; pass < 3; ++pass) {
    std::atomic<double> total{0.0};
    Stopwatch w;
    std::vector<std::thread> pool;
    for (unsigned i = 0; i < k; ++i)
      pool.emplace_back([&, i] {
        double s = 0.0;
        for (std::size_t j = i * n / k; j < (i + 1) * n / k; ++j) s += a[j];
        double cur = total.load();
        while (!total.compare_exchange_weak(cur, cur + s)) {
        }
      });
    for (auto& t : pool) t.join();
    const double sec = w.seconds();
    if (total.load() != double(n)) throw std::logic_error("bandwidth probe miscounted");
    best = std::max(best, double(n * sizeof(double)) / sec);
  }
  return best;
}

std::vector<std::uint32_t> random_cycle(std::uint32_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
  std::mt19937_64 rng(seed);
  // Sattolo: swapping each item only with an earlier one makes the permutation one cycle.
  for (std::uint32_t i = n; i-- > 1;) std::swap(order[i], order[std::uniform_int_distribution<std::uint32_t>(0, i - 1)(rng)]);
  return order;
}

double load_latency_ns(std::size_t bytes, bool quick, std::uint64_t seed) {
  constexpr std::size_t kLine = 64, kWords = kLine / sizeof(std::uint64_t);
  if (bytes < kLine) throw std::invalid_argument("load latency: a working set of at least one cache line");
  const auto lines = static_cast<std::uint32_t>(bytes / kLine);
  const std::vector<std::uint32_t> next = random_cycle(lines, seed);
  // Word 0 of each line holds the offset of the next line's word 0.
  std::vector<std::uint64_t> buf(std::size_t(lines) * kWords, 0);
  for (std::uint32_t i = 0; i < lines; ++i) buf[std::size_t(i) * kWords] = std::uint64_t(next[i]) * kWords;
  const std::size_t loads = quick ? (1u << 18) : (1u << 21);
  std::uint64_t at = 0;
  for (std::uint32_t i = 0; i < lines; ++i) at = buf[at];  // once round: every line touched
  double best = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    Stopwatch w;
    for (std::size_t i = 0; i < loads; ++i) at = buf[at];
    const double ns = 1e9 * w.seconds() / double(loads);
    best = pass == 0 ? ns : std::min(best, ns);
  }
  if (at >= buf.size()) throw std::logic_error("latency probe left its buffer");  // keeps the chain
  return best;
}

nlohmann::ordered_json to_json(const LatencyFigure& f) {
  nlohmann::ordered_json j;
  j["record"] = "latency";
  j["bytes"] = f.bytes;
  j["ns_per_load"] = f.ns_per_load;
  return j;
}

namespace {

const char* figure_name(TargetSpec::Figure f) {
  switch (f) {
    case TargetSpec::Figure::Ms: return "ms";
    case TargetSpec::Figure::VtkRatio: return "VTK ms / ms";
    case TargetSpec::Figure::SerialRatio: return "sequential ms / ms";
    case TargetSpec::Figure::SweepRatio: return "independent ms / sweep ms";
    case TargetSpec::Figure::VtkTreeRatio: return "VTK scalar tree ms / ms";
  }
  return "";
}

}  // namespace

std::string TargetCheck::text() const {
  std::ostringstream o;
  o << spec.plane << " " << spec.backend << " " << figure_name(spec.figure) << " " << std::fixed
    << std::setprecision(2) << value << " (" << (spec.at_most ? "<= " : ">= ") << std::setprecision(1) << spec.bound
    << "): " << (met ? "met" : "not met");
  return o.str();
}

nlohmann::ordered_json to_json(const TargetCheck& t) {
  nlohmann::ordered_json j;
  j["record"] = "target";
  j["sites"] = kTargetSites;
  j["plane"] = t.spec.plane;
  j["backend"] = t.spec.backend;
  j["figure"] = figure_name(t.spec.figure);
  j["bound"] = t.spec.bound;
  j["at_most"] = t.spec.at_most;
  j["value"] = t.value;
  j["met"] = t.met;
  return j;
}

std::vector<TargetCheck> check_targets(const SuiteResult& r) {
  std::vector<TargetCheck> out;
  for (const TargetSpec& t : targets()) {
    double value = 0;
    bool found = false;
    if (t.figure == TargetSpec::Figure::SweepRatio) {
      for (const SweepFigure& f : r.sweeps) {
        if (f.sites != kTargetSites || f.backend != t.backend) continue;
        value = f.ratio;
        found = true;
      }
    } else {
      for (const Record& x : r.records) {
        if (x.mesh != "torus3" || x.sites != kTargetSites || x.plane != t.plane || x.backend != t.backend) continue;
        value = t.figure == TargetSpec::Figure::Ms             ? x.median_ms
                : t.figure == TargetSpec::Figure::VtkRatio     ? x.ratio_to_vtk
                : t.figure == TargetSpec::Figure::VtkTreeRatio ? x.ratio_to_vtk_tree
                                                               : x.ratio_to_serial;
        found = t.figure == TargetSpec::Figure::Ms || value > 0;  // a ratio of 0 was not measured
      }
    }
    if (found) out.push_back({t, value, t.at_most ? value <= t.bound : value >= t.bound});
  }
  return out;
}

nlohmann::ordered_json to_json(const SweepFigure& f) {
  nlohmann::ordered_json j;
  j["record"] = "sweep";
  j["sites"] = f.sites;
  j["tets"] = f.tets;
  j["backend"] = f.backend;
  j["slices"] = f.slices;
  j["sweep_ms"] = f.sweep_ms;
  j["independent_ms"] = f.independent_ms;
  j["ratio"] = f.ratio;
  j["pairs"] = f.pairs;
  j["distinct_cut_tets"] = f.distinct;
  return j;
}

namespace {

SweepFigure measure_sweep(Engine& e, const TetComplex& c, const MeshSpec& m, int slices) {
  const glm::dvec4 along(0, 0, 0, 1), other(1, 0, 0, 0);
  auto offset = [&](int k) { return slices > 1 ? -7.0 + 14.0 * k / (slices - 1) : 0.0; };
  Surface s;
  SweepFigure f;
  f.sites = m.sites;
  f.tets = c.num_tets();
  f.backend = e.backend();
  f.slices = slices;
  e.slice(Hyperplane::make(other, 0.0), s);
  Stopwatch w;
  for (int k = 0; k < slices; ++k) e.slice(Hyperplane::make(along, offset(k)), s);
  f.sweep_ms = 1e3 * w.seconds();
  std::vector<bool> cut(static_cast<std::size_t>(c.num_tets()), false);
  for (int k = 0; k < slices; ++k) {
    e.slice(Hyperplane::make(other, 0.0), s);
    Stopwatch one;
    e.slice(Hyperplane::make(along, offset(k)), s);
    f.independent_ms += 1e3 * one.seconds();
    f.pairs += static_cast<std::int64_t>(s.active_tets.size());
    for (const hs_int t : s.active_tets) {
      f.distinct += cut[t] ? 0 : 1;
      cut[t] = true;
    }
  }
  f.ratio = f.sweep_ms > 0 ? f.independent_ms / f.sweep_ms : 0.0;
  return f;
}

}  // namespace

namespace {

// The user's figures on mesh m (benchsuite/commands.h): its file, its .vtu export (written once
// beside it, as `mesh --vtu` writes it), the commands in fresh processes.
std::vector<CommandFigure> user_figures(const SuiteOptions& o, const MeshSpec& m, const TetComplex& c) {
  CommandOptions co;
  co.executable = o.executable;
  co.file = cached_mesh_path(o.cache, m);
  co.sites = m.sites;
  co.tets = c.num_tets();
  co.scratch = o.cache;
  co.progress = o.progress;
  const char* display = std::getenv("DISPLAY");
  co.view = display && *display;
  if (has_isosurface_records()) {
    co.vtu = co.file.substr(0, co.file.size() - 4) + ".vtu";
    if (!fs::exists(co.vtu)) {
      if (o.progress) o.progress("writing the .vtu export for the VTK job: " + co.vtu);
      write_vtu(c, co.vtu);
    }
  }
  return run_command_figures(co);
}

}  // namespace

SuiteResult run_suite(const SuiteOptions& o) {
  SuiteResult result;
  int threads = 0;
  const std::vector<MeshSpec> all = meshes(o.quick);
  if (o.commands_only) {
    if (o.executable.empty()) throw std::runtime_error("bench --commands: the hyperslice binary is not known");
    const TetComplex c = cached_mesh(o.cache, all.back(), o.progress);
    result.commands = user_figures(o, all.back(), c);
    return result;
  }
  for (const auto& m : all) {
    const TetComplex c = cached_mesh(o.cache, m, o.progress);
    std::unique_ptr<Engine> serial = o.child_threads > 0 ? nullptr : make_engine(c, {Backend::Serial});
    auto opencl = make_engine(c, {Backend::OpenCL});
    if (threads == 0) {
      // The probe reads with as many threads as the device runs (PoCL: its pthreads, which
      // POCL_MAX_PTHREAD_COUNT sets), and with one for the sequential records.
      threads = static_cast<int>(opencl->parallelism());
      result.bandwidth_threads = static_cast<unsigned>(threads);
      result.bandwidth = read_bandwidth(o.quick, result.bandwidth_threads);
      result.bandwidth_one = read_bandwidth(o.quick, 1);
      if (o.child_threads == 0)
        for (const std::size_t b : latency_working_sets(o.quick)) result.latency.push_back({b, load_latency_ns(b, o.quick)});
    }
    for (const auto& p : planes()) {
      if (o.progress) o.progress(std::to_string(m.sites) + " sites, " + p.name);
      Record ro = measure(*opencl, c, m, p, o.repeat, result.bandwidth, threads);
      ro.stages = stages_of(c, Backend::OpenCL, p);
      Record rv, rt;
      // VTK's scalar tree where a section is small, which is what the tree is for.
      const bool tree = p.name == "w=6.6";
      const bool vtk = serial && vtk_plane_record(c, p, o.repeat, threads, ro, rv, tree ? &rt : nullptr);
      if (serial) {
        Record rs = measure(*serial, c, m, p, o.repeat, result.bandwidth_one, 1);
        rs.stages = stages_of(c, Backend::Serial, p);
        ro.ratio_to_serial = rs.median_ms / ro.median_ms;
        if (vtk) rs.ratio_to_vtk = rv.median_ms / rs.median_ms;
        if (vtk && tree) rs.ratio_to_vtk_tree = rt.median_ms / rs.median_ms;
        result.records.push_back(rs);
      }
      if (vtk) ro.ratio_to_vtk = rv.median_ms / ro.median_ms;
      if (vtk && tree) ro.ratio_to_vtk_tree = rt.median_ms / ro.median_ms;
      result.records.push_back(ro);
      if (vtk) result.records.push_back(rv);
      if (vtk && tree) result.records.push_back(rt);
    }
    if (o.child_threads == 0 && &m == &all.back()) {
      if (o.progress) o.progress(std::to_string(m.sites) + " sites, a sweep of 100 offsets against independent slices");
      for (Engine* e : {opencl.get(), serial.get()}) result.sweeps.push_back(measure_sweep(*e, c, m, 100));
      if (!o.executable.empty()) {
        serial.reset();
        opencl.reset();
        result.commands = user_figures(o, m, c);
      }
    }
  }
  if (o.child_threads == 0) run_isosurface_records(o, result);
  if (o.child_threads == 0 && !o.executable.empty())
    for (int t : {1, 2}) {
      if (o.progress) o.progress("OpenCL path with " + std::to_string(t) + " PoCL thread(s)");
      for (Record& r : run_child(o, t)) result.scaling.push_back(std::move(r));
    }
  return result;
}

std::string CommandTarget::text() const {
  std::ostringstream o;
  o << what << " " << std::setprecision(3) << value << " (" << (at_most ? "<= " : ">= ") << bound
    << "): " << (met ? "met" : "not met");
  return o.str();
}

nlohmann::ordered_json to_json(const CommandTarget& t) {
  nlohmann::ordered_json j;
  j["record"] = "command_target";
  j["target"] = t.what;
  j["value"] = t.value;
  j["bound"] = t.bound;
  j["at_most"] = t.at_most;
  j["met"] = t.met;
  return j;
}

std::vector<CommandTarget> check_command_targets(const std::vector<CommandFigure>& f) {
  std::vector<CommandTarget> out;
  const auto find = [&](const std::string& name) -> const CommandFigure* {
    for (const CommandFigure& c : f)
      if (c.name == name && c.sites == kTargetSites) return &c;
    return nullptr;
  };
  const auto add = [&](const std::string& what, double value, bool at_most, double bound) {
    out.push_back({what, value, bound, at_most, at_most ? value <= bound : value >= bound});
  };
  const CommandFigure* slice = find("slice -o out.vtp");
  const CommandFigure* vtk = find("vtk read+contour+write");
  if (slice) add("slice -o out.vtp s", slice->median_s, true, 1.0);
  if (slice && vtk) add("slice -o out.vtp, VTK's job / ours", vtk->median_s / slice->median_s, false, 2.0);
  if (slice) add("slice -o out.vtp peak memory / file", slice->peak_mib / slice->file_mib, true, 1.3);
  if (const CommandFigure* c = find("info")) add("info s", c->median_s, true, 0.3);
  if (const CommandFigure* c = find("validate")) add("validate (validated before) s", c->median_s, true, 0.3);
  if (const CommandFigure* c = find("validate --revalidate")) add("validate --revalidate (a first validation) s", c->median_s, true, 0.8);
  if (const CommandFigure* c = find("view to its first frame")) add("view to its first frame s", c->median_s, true, 1.5);
  return out;
}

}  // namespace hs::bench
