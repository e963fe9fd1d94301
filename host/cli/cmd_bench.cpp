// hyperslice bench: slicing throughput, stage by stage, against the sequential path and the
// machine's memory bandwidth, on the benchmark spec's meshes and hyperplanes
// (benchsuite/suite.h does the work).
#include <unistd.h>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "benchsuite/suite.h"
#include "cli/commands.h"
#include "cli/options.h"

namespace hs::cli {

namespace {

struct BenchArgs {
  bool quick = false, json = false;
  std::string cache;
  int repeat = 0;
  int child_threads = 0;  // internal: run only the OpenCL records in a child with this many threads
};

std::string self_executable() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  buf[n] = 0;
  return buf;
}

void print_table(const bench::SuiteResult& r) {
  std::cout << "read bandwidth " << std::fixed << std::setprecision(1) << r.bandwidth * 1e-9 << " GB/s ("
            << r.bandwidth_threads << " threads, as the OpenCL device), " << r.bandwidth_one * 1e-9
            << " GB/s (1 thread, the sequential records' floor)\n";
  if (!r.latency.empty()) {
    std::cout << "load latency (one dependent chain over a random cycle of cache lines):";
    for (const auto& l : r.latency)
      std::cout << " " << std::setprecision(0) << double(l.bytes) / 1024.0 << " KiB " << std::setprecision(1)
                << l.ns_per_load << " ns" << (&l == &r.latency.back() ? "\n" : ",");
  }
  std::cout
            << "sites    tets      plane    backend  cut     triangles  ms (min..max)         Mtets/s  floor ms  x floor"
               "  read MB  x read floor  vs serial  vs VTK\n";
  for (const auto& x : r.records) {
    std::cout << std::left << std::setw(9) << x.sites << std::setw(10) << x.tets << std::setw(9) << x.plane
              << std::setw(9) << x.backend << std::setw(8) << x.active << std::setw(11) << x.triangles << std::right
              << std::setprecision(2) << std::setw(7) << x.median_ms << " (" << x.min_ms << ".." << x.max_ms << ")  "
              << std::setw(7) << double(x.tets) / (x.median_ms * 1e3) << "  " << std::setw(8) << x.floor_ms << "  "
              << std::setw(7) << x.median_ms / x.floor_ms << "  " << std::setw(7) << x.read_bytes * 1e-6 << "  "
              << std::setw(12) << (x.read_floor_ms > 0 ? x.median_ms / x.read_floor_ms : 0.0) << "  ";
    std::ostringstream serial, vtk;
    if (x.ratio_to_serial > 0) serial << std::fixed << std::setprecision(2) << x.ratio_to_serial << "x";
    if (x.ratio_to_vtk > 0) vtk << std::fixed << std::setprecision(2) << x.ratio_to_vtk << "x";
    if (x.ratio_to_vtk_tree > 0) vtk << std::fixed << std::setprecision(2) << " (" << x.ratio_to_vtk_tree << "x tree)";
    if (x.index_build_ms > 0) vtk << "tree built in " << std::fixed << std::setprecision(0) << x.index_build_ms << " ms";
    std::cout << std::left << std::setw(11) << serial.str() << vtk.str() << std::right << "\n";
  }
  if (!r.isosurfaces.empty()) {
    const bench::ImportFigure& im = r.import;
    std::cout << "isosurfaces of an imported mesh: " << im.file << " (" << im.tets << " tetrahedra), imported in "
              << std::setprecision(2) << im.seconds << " s (";
    for (const auto& [name, s] : im.stages) std::cout << " " << name << " " << s;
    std::cout << " ), peak memory " << std::setprecision(0) << im.peak_mib << " MiB\n"
              << "isovalue  backend  triangles  ms (min..max)            vs serial  vs VTK\n";
    for (const auto& x : r.isosurfaces) {
      std::cout << std::left << std::setw(10) << x.plane << std::setw(9) << x.backend << std::setw(11) << x.triangles
                << std::right << std::setprecision(2) << std::setw(7) << x.median_ms << " (" << x.min_ms << ".."
                << x.max_ms << ")  " << std::setw(12);
      auto ratio = [](double v) {
        std::ostringstream t;
        t << std::fixed << std::setprecision(2) << v << "x";
        return v > 0 ? t.str() : std::string();
      };
      std::cout << ratio(x.ratio_to_serial) << "  " << std::setw(7) << ratio(x.ratio_to_vtk) << "\n";
    }
  }
  for (const auto& f : r.sweeps)
    std::cout << "sweep, " << f.sites << " sites, " << f.backend << ": " << f.slices << " offsets -7..7 along w in "
              << std::setprecision(1) << f.sweep_ms << " ms, the same slices independently " << f.independent_ms
              << " ms (" << std::setprecision(2) << f.ratio << "x); " << f.pairs << " cut (tetrahedron, offset) pairs over "
              << f.distinct << " cut tetrahedra, "
              << (f.distinct > 0 ? double(f.pairs) / double(f.distinct) : 0.0) << " offsets per cut tetrahedron\n";
  std::cout << "OpenCL path by PoCL threads (POCL_MAX_PTHREAD_COUNT):\n";
  for (const auto& x : r.scaling)
    std::cout << "  " << x.sites << " sites, " << x.plane << ", " << x.threads << " thread(s): " << std::setprecision(3)
              << x.median_ms << " ms\n";
  const std::vector<bench::TargetCheck> targets = bench::check_targets(r);
  if (!targets.empty()) {
    std::cout << "targets (" << bench::kTargetSites << " sites, this run):\n";
    for (const auto& t : targets) std::cout << "  " << t.text() << "\n";
  }
}

void run_bench(const BenchArgs& a) {
  bench::SuiteOptions o;
  o.quick = a.quick;
  o.repeat = a.repeat > 0 ? a.repeat : (a.quick ? 5 : 21);
  o.child_threads = a.child_threads;
  const std::string exe = self_executable();
  o.cache = !a.cache.empty() ? a.cache
            : exe.empty()    ? "bench-cache"
                             : (std::filesystem::path(exe).parent_path().parent_path() / "bench-cache").string();
  if (a.child_threads == 0) o.executable = exe;
  if (!a.json && a.child_threads == 0) o.progress = [](const std::string& line) { progress_line("bench", line); };
  const bench::SuiteResult r = bench::run_suite(o);
  if (!a.json && a.child_threads == 0) return print_table(r);
  for (const auto& x : r.records) print_json(bench::to_json(x));
  for (const auto& x : r.scaling) print_json(bench::to_json(x));
  for (const auto& x : r.isosurfaces) print_json(bench::to_json(x));
  for (const auto& f : r.sweeps) print_json(bench::to_json(f));
  for (const auto& l : r.latency) print_json(bench::to_json(l));
  if (a.child_threads == 0)  // a scaling child's records are the parent's to judge
    for (const auto& t : bench::check_targets(r)) print_json(bench::to_json(t));
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Slicing throughput: the OpenCL path against the sequential path, the machine's bandwidth and load latency, and (isosurfaces of an imported mesh) VTK");
  cmd->add_flag("--quick", a->quick, "the paper-size mesh only, few repetitions");
  cmd->add_flag("--json", a->json, "one JSON record per line (JSON Lines)");
  cmd->add_option("--cache", a->cache, "folder for the meshes (default: build/bench-cache)");
  cmd->add_option("--repeat", a->repeat, "timed slices per record (default 21, quick 5)");
  cmd->add_option("--child-threads", a->child_threads, "internal: thread-scaling child")->group("");
  cmd->callback([a] { run_bench(*a); });
}

}  // namespace hs::cli
