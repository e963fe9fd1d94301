// `hyperslice slice` as a library call: cut a complex file by hyperplanes n.x = d, report each
// section (topology, time, the self-intersection curves it meets) and write the surfaces.
#pragma once

#include <functional>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/engine.h"
#include "engine/surface.h"
#include "perf/timing.h"
#include "topology/selfcheck.h"

namespace hs {

struct SliceJob {
  std::string file;                     // a complex file (hyperslice mesh or import)
  glm::dvec4 normal{0, 0, 0, 1};        // any scale; normalized by Hyperplane::make
  std::string normal_text = "0,0,0,1";  // as the user wrote it (reports and file labels)
  // The offsets d, or with `isovalues` the field values f of a graph complex (cut at d = K f).
  std::vector<double> offsets{0.0};
  bool isovalues = false;
  // .ply, .obj, .vtp or .pvtp (a ParaView parallel file over one piece per process, each
  // written by its process), numbered _NNNN for several offsets; or .glb / .gltf, the whole
  // sweep in one glTF file (io/gltf_sweep.h).
  std::string output;
  EngineOptions engine;
  int repeat = 1;          // slices per offset; the report's time is their median
  bool crossings = false;  // the self-check once, its curves cut with every section
  // .vtp and .pvtp pieces: zlib-compressed arrays; glTF: quantized, meshopt-compressed meshes
  // (false: the raw floats, for readers without zlib or those extensions)
  bool compress = true;
  double near_miss = kNearMissFactor;
};

// What one rank of a distributed run did for the last slice of a section (rank 0 reports them
// all): its share, what the slice cut of its own, and where its time went.
struct RankFigures {
  int rank = 0;
  std::int64_t own_tets = 0, ghost_tets = 0;  // its share (the ghost layer beside its own)
  std::int64_t cut_tets = 0;                  // of its own, cut by this section
  double read_s = 0.0;                        // reading its share from the file, once
  double slice_ms = 0.0;                      // its engine's slice of its share
  double piece_ms = 0.0;                      // taking its own piece and packing it
  double exchange_ms = 0.0;                   // the gather to rank 0 (waiting included)
  double merge_ms = 0.0;                      // rank 0's merge of the pieces (0 on the others)
  std::int64_t bytes = 0;                     // of its piece, sent to rank 0
};

// One section of a job, as reported.
struct SectionReport {
  double offset = 0.0;
  std::string normal_text;
  glm::dvec4 normal{0, 0, 0, 1};  // as the job gave it (not normalized)
  std::optional<double> isovalue;  // a graph complex cut along w: the field value
  std::string field;
  double field_scale = 1.0;
  std::size_t tets = 0;              // of the complex
  const Surface* surface = nullptr;  // the section (valid during the callback)
  SurfaceTopology topology;
  std::string backend, device;
  Timing time;
  std::vector<StageTime> stages;  // EngineOptions::profile: the last slice's stages
  std::vector<RankFigures> ranks;  // a distributed run: each rank's, in rank order
  // With SliceJob::crossings:
  std::optional<bool> embedded;
  CrossingCurves crossing;
  std::vector<NearMiss> near;
  double near_miss = kNearMissFactor;
};

// --isovalues: the field values `values` of a graph complex (hyperslice import --field) as
// offsets K f of the hyperplane w = K f. Throws ArgumentError when `c` (read from `file`) is
// not a graph complex.
std::vector<double> isovalue_offsets(const TetComplex& c, const std::string& file, std::vector<double> values);
std::vector<double> isovalue_offsets(const ComplexFile& f, const std::string& file, std::vector<double> values);

// Runs the job: checks every output before any work (a sweep's files, and for .vtp the
// ParaView collection OUT.pvd, land together at the end or not at all), loads and validates
// the complex, refuses a bad hyperplane before slicing, slices each offset `repeat` times after
// one warm-up slice, and calls `on_section` for each section in order. Throws FileError for a
// file that cannot be read or an output that cannot be written, ArgumentError for a bad
// hyperplane or --isovalues on a complex that is not a field's graph, DeviceError from the
// engine.
void run_slice_job(const SliceJob& job, const std::function<void(const SectionReport&)>& on_section);

// What a slice job cuts with: the whole complex's engine, or a distributed run's ranks
// (cluster/distributed_slice.h), each slice a collective step of them all.
class SectionSource {
 public:
  virtual ~SectionSource() = default;
  virtual void slice(const Hyperplane& h, Surface& out) = 0;
  virtual std::string backend() const = 0;
  virtual std::string device() const = 0;
  virtual std::vector<StageTime> last_stages() const { return {}; }
  // A distributed run's ranks for the last slice (on the first rank; empty elsewhere, and for
  // one process).
  virtual std::vector<RankFigures> rank_figures() const { return {}; }
  // The self-check of the whole complex (--crossings); none where the source holds only a part.
  virtual std::optional<SelfCheck> selfcheck() { return std::nullopt; }
  // A parallel file's pieces (-o OUT.pvtp): how many there are, which one this process writes,
  // and its piece of the last slice (`last`, what slice() gave this process, for a source of
  // one piece).
  virtual int pieces() const { return 1; }
  virtual int piece_index() const { return 0; }
  virtual const Surface& piece(const Surface& last) const { return last; }
  // Called on every process once its outputs are staged, before they land: where the source is
  // a run's ranks, it returns on each only when all have staged theirs.
  virtual void before_commit() {}
};

// What the reports and the files say of the complex.
struct SliceSubject {
  std::string provenance, field_name;
  double field_scale = 1.0;
  std::int64_t tets = 0;
};

// The job's arguments (an offset, --repeat) and every output checked before any work, as
// run_slice_job does first. Throws ArgumentError, FileError.
void check_slice_job(const SliceJob& job);

// run_slice_job's slicing, reporting and writing over any source. Precondition: check_slice_job
// passed (on the rank that writes, for a distributed run). With `writes` false (every rank of a
// distributed run but the first) it slices as often as the job asks and neither reports nor
// writes.
void run_slice_job_on(const SliceJob& job, const SliceSubject& subject, SectionSource& source, bool writes,
                      const std::function<void(const SectionReport&)>& on_section);

// The report as one JSON object (the slice command's --json line) and as text (its line, and a
// second with the crossings).
nlohmann::ordered_json to_json(const SectionReport& r);
std::string describe(const SectionReport& r);

// The JSON of a section's topology, shared by every report that has one.
nlohmann::ordered_json to_json(const SurfaceTopology& t);
// Merged per-stage milliseconds as one object, stage by stage.
nlohmann::ordered_json stages_json(const std::vector<StageTime>& stages);

}  // namespace hs
