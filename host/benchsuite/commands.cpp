#include "benchsuite/commands.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "files/child_process.h"

namespace hs::bench {

namespace {

double mib_of_file(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? double(st.st_size) / (1024.0 * 1024.0) : 0.0;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

nlohmann::ordered_json to_json(const CommandFigure& f) {
  nlohmann::ordered_json j;
  j["record"] = "command";
  j["command"] = f.name;
  j["args"] = f.args;
  j["sites"] = f.sites;
  j["tets"] = f.tets;
  j["file_mib"] = f.file_mib;
  j["wall_s"] = f.wall_s;
  j["median_s"] = f.median_s;
  j["peak_mib"] = f.peak_mib;
  j["peak_per_file"] = f.file_mib > 0 ? f.peak_mib / f.file_mib : 0.0;
  return j;
}

std::vector<CommandFigure> run_command_figures(const CommandOptions& o) {
  const std::string out_vtp = o.scratch + "/out.vtp", vtk_vtp = o.scratch + "/vtk.vtp";
  std::vector<CommandFigure> f;
  const auto add = [&](const std::string& name, std::vector<std::string> args, const std::string& file) {
    CommandFigure c;
    c.name = name;
    c.args = std::move(args);
    c.sites = o.sites;
    c.tets = o.tets;
    c.file_mib = mib_of_file(file);
    f.push_back(std::move(c));
  };
  add("slice -o out.vtp", {"slice", o.file, "--offset", "2.9", "-o", out_vtp}, o.file);
  add("info", {"info", o.file}, o.file);
  add("validate", {"validate", o.file}, o.file);
  add("validate --revalidate", {"validate", o.file, "--revalidate"}, o.file);
  add("timeline", {"timeline", o.file, "--json"}, o.file);
  if (o.view) add("view to its first frame", {"view", o.file, "--frames", "1", "-q"}, o.file);
  if (!o.vtu.empty())
    add("vtk read+contour+write", {"bench", "--vtk-job", o.vtu, "--vtk-offset", "2.9", "--vtk-output", vtk_vtp}, o.vtu);
  // Validated once before, as a user's second command finds the file.
  // The peak from the child itself (VmHWM at its exit, main.cpp): wait4's maxrss would count
  // this process's image, which the child shares between fork and exec.
  const std::string peak_file = o.scratch + "/peak.txt";
  const auto run = [&](const std::vector<std::string>& args, double* peak) {
    ChildSpec spec;
    spec.program = o.executable;
    spec.args = args;
    spec.env = {"HS_PEAK_REPORT=" + peak_file};
    std::remove(peak_file.c_str());
    const ChildResult r = run_child(spec);
    if (!r.ok()) throw std::runtime_error("bench: hyperslice " + args.front() + " failed (" + r.describe(0) + ")");
    if (peak) {
      std::ifstream in(peak_file);
      double kib = 0;
      if (!(in >> kib)) throw std::runtime_error("bench: hyperslice " + args.front() + " reported no peak memory");
      *peak = kib / 1024.0;
    }
    return r.wall_s;
  };
  run({"validate", o.file}, nullptr);
  for (int round = 0; round < o.runs; ++round)
    for (CommandFigure& c : f) {
      if (o.progress) o.progress("the user's figures, round " + std::to_string(round + 1) + ": " + c.name);
      double peak = 0;
      c.wall_s.push_back(run(c.args, &peak));
      c.peak_mib = std::max(c.peak_mib, peak);
    }
  for (CommandFigure& c : f) c.median_s = median(c.wall_s);
  return f;
}

}  // namespace hs::bench
