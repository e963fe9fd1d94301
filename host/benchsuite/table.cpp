// The suite's results as the table `hyperslice bench` prints.
#include <iomanip>
#include <ostream>
#include <sstream>

#include "benchsuite/suite.h"

namespace hs::bench {

namespace {

void describe_records(std::ostream& out, const SuiteResult& r) {
  out << "read bandwidth " << std::fixed << std::setprecision(1) << r.bandwidth * 1e-9 << " GB/s ("
      << r.bandwidth_threads << " threads, as the OpenCL device), " << r.bandwidth_one * 1e-9
      << " GB/s (1 thread, the sequential records' floor)\n";
  if (!r.latency.empty()) {
    out << "load latency (one dependent chain over a random cycle of cache lines):";
    for (const auto& l : r.latency)
      out << " " << std::setprecision(0) << double(l.bytes) / 1024.0 << " KiB " << std::setprecision(1) << l.ns_per_load
          << " ns" << (&l == &r.latency.back() ? "\n" : ",");
  }
  out << "sites    tets      plane    backend  cut     triangles  ms (min..max)         Mtets/s  floor ms  x floor"
         "  read MB  x read floor  vs serial  vs VTK\n";
  for (const auto& x : r.records) {
    out << std::left << std::setw(9) << x.sites << std::setw(10) << x.tets << std::setw(9) << x.plane << std::setw(9)
        << x.backend << std::setw(8) << x.active << std::setw(11) << x.triangles << std::right << std::setprecision(2)
        << std::setw(7) << x.median_ms << " (" << x.min_ms << ".." << x.max_ms << ")  " << std::setw(7)
        << double(x.tets) / (x.median_ms * 1e3) << "  " << std::setw(8) << x.floor_ms << "  " << std::setw(7)
        << x.median_ms / x.floor_ms << "  " << std::setw(7) << x.read_bytes * 1e-6 << "  " << std::setw(12)
        << (x.read_floor_ms > 0 ? x.median_ms / x.read_floor_ms : 0.0) << "  ";
    std::ostringstream serial, vtk;
    if (x.ratio_to_serial > 0) serial << std::fixed << std::setprecision(2) << x.ratio_to_serial << "x";
    if (x.ratio_to_vtk > 0) vtk << std::fixed << std::setprecision(2) << x.ratio_to_vtk << "x";
    if (x.ratio_to_vtk_tree > 0) vtk << std::fixed << std::setprecision(2) << " (" << x.ratio_to_vtk_tree << "x tree)";
    if (x.index_build_ms > 0)
      vtk << "tree built in " << std::fixed << std::setprecision(0) << x.index_build_ms << " ms";
    out << std::left << std::setw(11) << serial.str() << vtk.str() << std::right << "\n";
  }
}

void describe_isosurfaces(std::ostream& out, const SuiteResult& r) {
  if (r.isosurfaces.empty()) return;
  {
    const ImportFigure& im = r.import;
    out << "isosurfaces of an imported mesh: " << im.file << " (" << im.tets << " tetrahedra), imported in "
        << std::setprecision(2) << im.seconds << " s (";
    for (const auto& [name, s] : im.stages) out << " " << name << " " << s;
    out << " ), peak memory " << std::setprecision(0) << im.peak_mib << " MiB\n"
        << "isovalue  backend  triangles  ms (min..max)            vs serial  vs VTK\n";
    for (const auto& x : r.isosurfaces) {
      out << std::left << std::setw(10) << x.plane << std::setw(9) << x.backend << std::setw(11) << x.triangles
          << std::right << std::setprecision(2) << std::setw(7) << x.median_ms << " (" << x.min_ms << ".." << x.max_ms
          << ")  " << std::setw(12);
      auto ratio = [](double v) {
        std::ostringstream t;
        t << std::fixed << std::setprecision(2) << v << "x";
        return v > 0 ? t.str() : std::string();
      };
      out << ratio(x.ratio_to_serial) << "  " << std::setw(7) << ratio(x.ratio_to_vtk) << "\n";
    }
  }
}

void describe_sweeps_and_scaling(std::ostream& out, const SuiteResult& r) {
  for (const auto& f : r.sweeps)
    out << "sweep, " << f.sites << " sites, " << f.backend << ": " << f.slices << " offsets -7..7 along w in "
        << std::setprecision(1) << f.sweep_ms << " ms, the same slices independently " << f.independent_ms << " ms ("
        << std::setprecision(2) << f.ratio << "x); " << f.pairs << " cut (tetrahedron, offset) pairs over "
        << f.distinct << " cut tetrahedra, " << (f.distinct > 0 ? double(f.pairs) / double(f.distinct) : 0.0)
        << " offsets per cut tetrahedron\n";
  out << "OpenCL path by PoCL threads (POCL_MAX_PTHREAD_COUNT):\n";
  for (const auto& x : r.scaling)
    out << "  " << x.sites << " sites, " << x.plane << ", " << x.threads << " thread(s): " << std::setprecision(3)
        << x.median_ms << " ms\n";
  const std::vector<TargetCheck> targets = check_targets(r);
  if (!targets.empty()) {
    out << "targets (" << kTargetSites << " sites, this run):\n";
    for (const auto& t : targets) out << "  " << t.text() << "\n";
  }
}

}  // namespace

std::string describe(const SuiteResult& r) {
  std::ostringstream out;
  if (!r.records.empty()) {  // a --commands run has the user's figures only
    describe_records(out, r);
    describe_isosurfaces(out, r);
    describe_sweeps_and_scaling(out, r);
  }
  if (!r.commands.empty()) {
    out << "\nthe user's figures: whole commands, each in a fresh process (median of " << r.commands.front().wall_s.size()
        << " runs, alternating), " << r.commands.front().sites << " sites, " << r.commands.front().tets
        << " tetrahedra\n";
    for (const CommandFigure& c : r.commands)
      out << "  " << std::left << std::setw(28) << c.name << std::right << std::fixed << std::setprecision(2)
          << std::setw(8) << c.median_s << " s   peak " << std::setprecision(0) << std::setw(6) << c.peak_mib
          << " MiB (" << std::setprecision(2) << (c.file_mib > 0 ? c.peak_mib / c.file_mib : 0.0) << "x its file of "
          << std::setprecision(0) << c.file_mib << " MiB)\n";
    for (const CommandTarget& t : check_command_targets(r.commands)) out << "  target: " << t.text() << "\n";
  }
  return out.str();
}

}  // namespace hs::bench
