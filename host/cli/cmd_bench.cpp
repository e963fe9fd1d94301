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
  bool commands = false;  // only the user's figures
  std::string vtk_job, vtk_output;  // internal: the VTK job of the user's figures
  double vtk_offset = 0;
};

std::string self_executable() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  buf[n] = 0;
  return buf;
}

void run_bench(const BenchArgs& a) {
  if (!a.vtk_job.empty()) {
    bench::run_vtk_user_job(a.vtk_job, a.vtk_offset, a.vtk_output);
    return;
  }
  bench::SuiteOptions o;
  o.commands_only = a.commands;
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
  for (const auto& c : r.commands) print_json(bench::to_json(c));
  if (a.child_threads == 0) {  // a scaling child's records are the parent's to judge
    for (const auto& t : bench::check_targets(r)) print_json(bench::to_json(t));
    for (const auto& t : bench::check_command_targets(r.commands)) print_json(bench::to_json(t));
  }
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
  cmd->add_flag("--commands", a->commands,
                "only the user's figures: whole commands in fresh processes (slice -o, info, validate, timeline, view) "
                "beside VTK's read + contour + write, with their peak memory, on the largest mesh");
  cmd->add_option("--vtk-job", a->vtk_job, "internal: the VTK job of the user's figures, on this .vtu")->group("");
  cmd->add_option("--vtk-offset", a->vtk_offset, "internal")->group("");
  cmd->add_option("--vtk-output", a->vtk_output, "internal")->group("");
  cmd->callback([a] { run_bench(*a); });
}

}  // namespace hs::cli
