// hyperslice slice: cut a complex by hyperplanes, report the sections, write surfaces
// (jobs/slice_job.h does the work).
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "cli/options.h"
#include "files/error.h"
#include "jobs/slice_job.h"
#ifdef HS_WITH_MPI
#include "cluster/mpi_run.h"
#endif

namespace hs::cli {

namespace {

struct SliceArgs {
  std::string file, output, sweep, isovalues, normal = "0,0,0,1", device;
  double offset = 0.0;
  EngineOptions engine;
  bool json = false;
  int repeat = 1;
  bool crossings = false;              // run the self-check and cut its double points with each section
  bool no_compress = false;            // .vtp arrays and glTF meshes uncompressed
  double near_miss = kNearMissFactor;  // flag components closer than this many local mesh sizes
};

int parse_device(const std::string& text) {
  std::size_t used = 0;
  int index = -1;
  try {
    index = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || index < 0) throw ArgumentError("--device must be an index or 'list'");
  return index;
}

void run_slice(const SliceArgs& a) {
  if (a.device == "list") {
    const auto devices = list_opencl_devices();
    if (devices.empty()) std::cout << "no OpenCL platform or device found\n";
    for (const auto& d : devices) std::cout << d << "\n";
    return;
  }
  if (a.file.empty()) throw ArgumentError("slice: a complex FILE is required");
  SliceJob job;
  job.file = a.file;
  job.normal = parse_normal(a.normal);
  job.normal_text = a.normal;
  job.offsets = requested_offsets(a.offset, a.sweep, a.isovalues, job.normal);
  job.isovalues = !a.isovalues.empty();
  job.output = a.output;
  job.engine = a.engine;
  if (!a.device.empty()) job.engine.device = parse_device(a.device);
  job.repeat = a.repeat;
  job.crossings = a.crossings;
  job.compress = !a.no_compress;
  job.near_miss = a.near_miss;
  const auto report = [&](const SectionReport& r) {
    if (a.json) print_json(to_json(r));
    else std::cout << describe(r);
  };
#ifdef HS_WITH_MPI
  if (mpi_size() > 1) return run_distributed_slice(job, report);
#else
  // Started by mpirun, a build without MPI would run the whole job once per rank.
  if (const char* ranks = std::getenv("OMPI_COMM_WORLD_SIZE"); ranks && std::atoi(ranks) > 1)
    throw ArgumentError("this hyperslice was built without MPI (-DHS_WITH_MPI=OFF): run slice without mpirun");
#endif
  run_slice_job(job, report);
}

}  // namespace

void add_slice_command(CLI::App& app) {
  auto a = std::make_shared<SliceArgs>();
  CLI::App* cmd = app.add_subcommand("slice", "Cut a complex by the hyperplane n.x = d and report or write the section");
  cmd->add_option("file", a->file, "complex file written by 'hyperslice mesh'");
  add_revalidate_option(cmd);
  auto* off = cmd->add_option("--offset", a->offset, "offset d of the hyperplane n.x = d (n normalized); a vertex on it (n.x = d exactly) counts as above, so a section never holds a face of a tetrahedron")->capture_default_str();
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
  cmd->add_option("-o,--output", a->output, "write the section: .ply, .obj, .vtp, .pvtp (ParaView's parallel file: OUT_K.vtp beside it, one piece per MPI rank, each written by its rank), or .glb / .gltf (glTF 2.0: the whole sweep in one file, a node per offset shown in turn by its animation, meshopt-compressed); the others numbered for a sweep, which gets OUT.pvd too for .vtp and .pvtp");
  cmd->add_flag("--json", a->json, "one JSON object per offset");
  cmd->add_flag("--no-compress", a->no_compress,
                "write raw arrays: .vtp without zlib (compressed by default, as ParaView saves), .glb / .gltf "
                "with the engine's floats, not quantized and meshopt-compressed (for readers without those "
                "extensions: Blender, VTK), about three times the size");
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
