// The benchmark suite behind `hyperslice bench`: records per mesh, hyperplane and backend of
// the spec (benchsuite/spec.h), with per-stage times, the bandwidth floor, and thread scaling
// of the OpenCL path in child processes.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "benchsuite/commands.h"
#include "benchsuite/spec.h"
#include "complex/complex.h"
#include "engine/engine.h"

namespace hs::bench {

struct Record {
  std::string mesh = "torus3";  // torus3 (sites = its sites) or box (sites = its points; isosurfaces)
  std::int64_t sites = 0, tets = 0, vertices = 0, active = 0, triangles = 0;
  std::string plane, backend, device;
  int threads = 0;
  double median_ms = 0, min_ms = 0, max_ms = 0, bytes_per_tet = 0, floor_ms = 0, peak_mib = 0;
  double bandwidth_gb_s = 0;    // the probe with the record's thread count
  // The bytes the slice reads (engine.h, slice_bytes_read: live blocks, active set, surface)
  // and one pass over them at bandwidth_gb_s: the floor of what this slice touches, beside
  // floor_ms (one pass over the whole resident complex).
  double read_bytes = 0, read_floor_ms = 0;
  double ratio_to_serial = 0;  // serial ms / this ms (same process); 0 when not measured
  double ratio_to_vtk = 0;     // VTK's ms / this ms (same process); 0 when not measured
  // VTK with its scalar tree (record "vtk-tree", small sections): its ms / this ms, and for
  // that record the first contour's ms, which builds the tree.
  double ratio_to_vtk_tree = 0, index_build_ms = 0;
  std::vector<StageTime> stages;
};

// One JSON object per record (the `bench --json` line), and back.
nlohmann::ordered_json to_json(const Record& r);
// Throws nlohmann::json::exception when a field is missing or of the wrong type.
Record record_from_json(const nlohmann::json& j);

// The slice records of `bench --json` output (one JSON object per line), skipping the other
// figures (sweeps, latency, targets: lines with a "record" key). Throws std::runtime_error
// naming `source` and the JSON error for a line that is not a complete record.
std::vector<Record> records_from_json_lines(const std::string& text, const std::string& source);

struct SuiteOptions {
  bool quick = false;
  std::string cache;          // folder of the cached meshes
  int repeat = 21;            // timed slices per record
  int child_threads = 0;      // > 0: this process is a scaling child (OpenCL records only)
  std::string executable;     // the hyperslice binary, run for the scaling children; empty: none
  std::function<void(const std::string&)> progress;  // one line per step; may be empty
  bool commands_only = false;  // only the user's figures (benchsuite/commands.h), on the largest mesh
};

// The import of the isosurface records' mesh, timed in the run.
struct ImportFigure {
  std::string file;
  std::int64_t tets = 0, vertices = 0;
  double seconds = 0, peak_mib = 0;
  std::vector<std::pair<std::string, double>> stages;  // name, seconds
};

// A sweep against independent slices, on one mesh and path: `slices` offsets from -7 to 7
// along w in order (a run with one normal: the engine reuses its interval index and heights),
// against the same slices each the first with its normal (a slice with another normal, untimed,
// before each). Totals in ms; ratio = independent / sweep. What reuse between offsets could
// share at most: pairs, the cut (tetrahedron, offset) pairs summed over the sweep, against
// distinct, the tetrahedra cut by at least one offset; pairs / distinct bounds what doing each
// cut tetrahedron's work once for all its offsets would save of that work (each pair's own
// edge points, vertices and triangles are distinct outputs and cannot be shared at all).
struct SweepFigure {
  std::int64_t sites = 0, tets = 0;
  std::string backend;
  int slices = 0;
  double sweep_ms = 0, independent_ms = 0, ratio = 0;
  std::int64_t pairs = 0, distinct = 0;
};
nlohmann::ordered_json to_json(const SweepFigure& f);

// One dependent chain of loads over a working set of `bytes` (load_latency_ns).
struct LatencyFigure {
  std::size_t bytes = 0;
  double ns_per_load = 0;
};
nlohmann::ordered_json to_json(const LatencyFigure& f);

struct SuiteResult {
  double bandwidth = 0.0;              // bytes per second, read by as many threads as the OpenCL device has
  unsigned bandwidth_threads = 0;      // compute units
  double bandwidth_one = 0.0;          // by one thread (the floor of the sequential records)
  std::vector<Record> records;         // this process: serial and OpenCL, per mesh and plane
  std::vector<Record> scaling;         // the children's OpenCL records, threads 1 then 2
  // Built with VTK: per isovalue, the OpenCL, sequential and VTK records (backend "vtk"), and
  // the import that made their complex. Empty without VTK.
  std::vector<Record> isosurfaces;
  ImportFigure import;
  std::vector<SweepFigure> sweeps;     // the largest mesh, both paths
  std::vector<LatencyFigure> latency;  // by working-set size, smallest first
  std::vector<CommandFigure> commands; // the user's figures on the largest mesh (with an executable)
};

// The user's targets (on the 800,000-site file): slice -o out.vtp <= 1.0 s and at least 2x the
// VTK job, info and validate (validated before) <= 0.3 s, a first validation <= 0.8 s, view to
// its first frame <= 1.5 s, a slice's peak memory <= 1.3x the file. Only those whose figures
// are in the run.
struct CommandTarget {
  std::string what;
  double value = 0, bound = 0;
  bool at_most = true, met = false;
  std::string text() const;
};
std::vector<CommandTarget> check_command_targets(const std::vector<CommandFigure>& f);
nlohmann::ordered_json to_json(const CommandTarget& t);

// A target of the spec (benchsuite/spec.h, targets) against the run: the figure's value, and
// whether it meets the bound.
struct TargetCheck {
  TargetSpec spec;
  double value = 0;
  bool met = false;
  std::string text() const;  // "w=2.9 opencl ms 9.54 (<= 7.0): not met"
};
nlohmann::ordered_json to_json(const TargetCheck& t);

// The spec's targets whose records are in the run (none in a --quick run, which has no
// 800,000-site mesh), in the spec's order.
std::vector<TargetCheck> check_targets(const SuiteResult& r);

// Whether this build has the isosurface records (VTK).
bool has_isosurface_records();

// The paper's 3-torus with m's sites and seed, loaded from `dir` or meshed and cached there.
std::string cached_mesh_path(const std::string& dir, const MeshSpec& m);
TetComplex cached_mesh(const std::string& dir, const MeshSpec& m,
                       const std::function<void(const std::string&)>& progress = {});

// Read bandwidth of this machine: `threads` threads summing a 256 MiB buffer (64 MiB quick),
// best of three passes, in bytes per second.
double read_bandwidth(bool quick, unsigned threads);

// A random cycle through n >= 1 items (Sattolo's algorithm): following next from any item
// visits all n before it comes back.
std::vector<std::uint32_t> random_cycle(std::uint32_t n, std::uint64_t seed);

// Latency of one dependent chain of loads over a random cycle through the cache lines of a
// buffer of `bytes` (at least one line): nanoseconds per load, best of two passes. What a
// gather that no prefetcher predicts costs on this machine at that working-set size (the
// slice's sparse gathers, the router's walks). Throws std::invalid_argument below 64 bytes.
double load_latency_ns(std::size_t bytes, bool quick, std::uint64_t seed = 1);

// Runs the suite. Throws std::runtime_error when a child's output cannot be read, and what
// the engine and the mesher throw.
SuiteResult run_suite(const SuiteOptions& o);

// The results as the table `hyperslice bench` prints (benchsuite/table.cpp).
std::string describe(const SuiteResult& r);

}  // namespace hs::bench
