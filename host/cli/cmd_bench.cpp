// hyperslice bench: slicing throughput, stage by stage, against the sequential path and the
// machine's memory bandwidth, on the benchmark spec's meshes and hyperplanes
// (benchsuite/suite.h does the work).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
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
  if (!a.json && a.child_threads == 0) {
    std::cout << bench::describe(r);
    return;
  }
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
