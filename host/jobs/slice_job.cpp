#include "jobs/slice_job.h"

#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>

#include "complex/complex_file.h"
#include "complex/trusted_file.h"
#include "files/atomic_file.h"
#include "files/error.h"
#include "io/gltf_sweep.h"
#include "io/surface_writers.h"

namespace hs {

namespace {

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

// What a section's file says of it: the complex, the hyperplane in full (the section's x, y, z
// are along e1, e2, e3), the counts, and the crossings where the job has them. A piece of a
// parallel file (piece >= 0) has its own counts, its number and the count of pieces, and not
// the whole section's topology (that is in the report).
SectionLabels labels_of(const SectionReport& r, const std::string& provenance, const Hyperplane& h,
                        const Surface* piece = nullptr, int piece_index = -1, int pieces = 0) {
  SectionLabels labels;
  labels.texts.push_back({"complex", provenance});
  labels.vectors.push_back({"normal", r.normal});
  labels.numbers.push_back({"offset", r.offset});
  labels.vectors.push_back({"unit_normal", glm::dvec4(h.normal)});
  labels.vectors.push_back({"e1", glm::dvec4(h.e1)});
  labels.vectors.push_back({"e2", glm::dvec4(h.e2)});
  labels.vectors.push_back({"e3", glm::dvec4(h.e3)});
  const Surface& counted = piece ? *piece : *r.surface;
  labels.numbers.push_back({"triangles", double(counted.num_triangles())});
  labels.numbers.push_back({"vertices", double(counted.num_vertices())});
  if (piece) {
    labels.numbers.push_back({"piece", double(piece_index)});
    labels.numbers.push_back({"pieces", double(pieces)});
  } else {
    labels.numbers.push_back({"euler", double(r.topology.euler)});
    labels.numbers.push_back({"components", double(r.topology.components)});
  }
  if (r.isovalue) {
    labels.texts.push_back({"field", r.field});
    labels.numbers.push_back({"isovalue", *r.isovalue});
  }
  if (r.embedded) {
    labels.numbers.push_back({"self_intersection_curves", double(r.crossing.curves)});
    labels.numbers.push_back({"self_intersection_length", r.crossing.length});
    if (!piece) labels.numbers.push_back({"near_misses", double(r.near.size())});
  }
  return labels;
}

// Every output path of the job, checked (none written yet); the .pvd's path or "".
std::vector<std::string> output_paths(const SliceJob& job, std::size_t count, std::string& pvd) {
  std::vector<std::string> paths;
  if (job.output.empty()) return paths;
  // A glTF file holds the whole sweep, a node per offset.
  if (is_gltf_path(job.output)) {
    if (!gltf_available())
      throw ArgumentError("-o " + job.output + ": this build writes no glTF (configured with -DHS_WITH_GLTF=OFF)");
    if (job.crossings) throw ArgumentError("-o " + job.output + ": a glTF sweep has no self-intersection curves; use .vtp");
    check_output_path(job.output);
    return {job.output};
  }
  for (std::size_t k = 0; k < count; ++k) {
    paths.push_back(numbered(job.output, k, count));
    if (ends_with(paths.back(), ".pvtp")) check_output_path(paths.back());  // its pieces: each process its own
    else check_surface_path(paths.back());
    // A PLY's crossing curves land beside it, in a file of their own.
    if (job.crossings && ends_with(paths.back(), ".ply")) check_output_path(crossings_path(paths.back()));
  }
  // A VTP sweep (or one of parallel files) also gets a ParaView collection, OUT.pvd, timed by
  // offset (or isovalue).
  const bool parallel = ends_with(job.output, ".pvtp");
  if (paths.size() > 1 && (ends_with(job.output, ".vtp") || parallel)) {
    pvd = job.output.substr(0, job.output.size() - (parallel ? 5 : 4)) + ".pvd";
    check_output_path(pvd);
  }
  return paths;
}

}  // namespace

namespace {

std::vector<double> scaled_isovalues(bool graph, double scale, const std::string& file, std::vector<double> values) {
  if (!graph)
    throw ArgumentError("--isovalues: " + file +
                        " is not the graph of a field (made by 'hyperslice import --field'); use --sweep");
  for (double& v : values) v *= scale;
  return values;
}

}  // namespace

std::vector<double> isovalue_offsets(const TetComplex& c, const std::string& file, std::vector<double> values) {
  return scaled_isovalues(c.is_graph(), c.field_scale, file, std::move(values));
}

std::vector<double> isovalue_offsets(const ComplexFile& f, const std::string& file, std::vector<double> values) {
  return scaled_isovalues(!f.field_name().empty(), f.field_scale(), file, std::move(values));
}

namespace {

// The whole complex's engine as a section source.
class EngineSource final : public SectionSource {
 public:
  explicit EngineSource(Engine& e) : e_(e) {}
  void slice(const Hyperplane& h, Surface& out) override { e_.slice(h, out); }
  std::string backend() const override { return e_.backend(); }
  std::string device() const override { return e_.device(); }
  std::vector<StageTime> last_stages() const override { return e_.last_stages(); }
  std::optional<SelfCheck> selfcheck() override { return run_selfcheck(e_); }

 private:
  Engine& e_;
};

}  // namespace

void run_slice_job(const SliceJob& job, const std::function<void(const SectionReport&)>& on_section) {
  check_slice_job(job);
  // The file's arrays go to the engine as they lie in its bytes: no TetComplex is made.
  const TrustedFile trusted = open_valid_complex(job.file, ComplexFile::Arrays::Engine);
  const ComplexFile& c = trusted.file;
  SliceSubject subject{c.provenance(), c.field_name(), c.field_scale(), c.num_tets()};
  std::unique_ptr<Engine> engine = make_engine(c, job.engine);
  EngineSource source(*engine);
  run_slice_job_on(job, subject, source, true, on_section);
}

void check_slice_job(const SliceJob& job) {
  if (job.offsets.empty()) throw ArgumentError("slice: no offset to cut at");
  if (job.repeat < 1) throw ArgumentError("--repeat must be at least 1");
  std::string pvd;
  output_paths(job, job.offsets.size(), pvd);
}

void run_slice_job_on(const SliceJob& job, const SliceSubject& c, SectionSource& source, bool writes,
                      const std::function<void(const SectionReport&)>& on_section) {
  std::string pvd;
  const std::vector<std::string> paths = writes ? output_paths(job, job.offsets.size(), pvd) : std::vector<std::string>{};
  const std::vector<double> offsets =
      job.isovalues ? scaled_isovalues(!c.field_name.empty(), c.field_scale, job.file, job.offsets) : job.offsets;
  for (double d : offsets) Hyperplane::make(job.normal, d);  // refuses a bad hyperplane before slicing
  // A parallel file: every process writes its piece of each section.
  const bool parallel = ends_with(job.output, ".pvtp");
  std::vector<std::string> my_pieces;
  if (parallel)
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      my_pieces.push_back(pvtp_piece_path(numbered(job.output, k, offsets.size()), source.piece_index()));
      check_output_path(my_pieces.back());
    }
  OutputSet outputs;
  std::vector<TimeStep> steps;
  std::unique_ptr<GltfSweep> gltf;
  if (writes && !paths.empty() && is_gltf_path(paths[0])) gltf = std::make_unique<GltfSweep>(job.compress);
  std::optional<SelfCheck> check;  // the double points once, for every section of the run
  if (job.crossings) {
    check = source.selfcheck();
    if (!check) throw ArgumentError("--crossings: the self-check needs the whole complex; not in a distributed run");
  }
  Surface s;
  // One slice before timing: PoCL compiles each kernel's work-group function on first use.
  source.slice(Hyperplane::make(job.normal, offsets[0]), s);
  const bool isosurface = !c.field_name.empty() && job.normal == glm::dvec4(0, 0, 0, 1);
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const Hyperplane h = Hyperplane::make(job.normal, offsets[k]);
    SectionReport r;
    r.time = time_repeated(job.repeat, [&] { source.slice(h, s); });
    r.offset = offsets[k];
    r.normal_text = job.normal_text;
    r.normal = job.normal;
    if (isosurface) r.isovalue = offsets[k] / c.field_scale, r.field = c.field_name, r.field_scale = c.field_scale;
    r.tets = static_cast<std::size_t>(c.tets);
    r.surface = &s;
    if (check) {
      r.embedded = check->embedded();
      r.crossing = section_crossings(check->surface, h);
    }
    if (parallel) {
      const Surface& mine = source.piece(s);
      write_vtp(mine, my_pieces[k], &outputs, labels_of(r, c.provenance, h, &mine, source.piece_index(), source.pieces()),
                check ? &r.crossing.lines : nullptr, job.compress);
    }
    if (!writes) continue;  // a rank other than the first: its slices only take part
    r.topology = analyze(s);
    r.backend = source.backend();
    r.device = source.device();
    if (job.engine.profile) r.stages = source.last_stages();
    r.ranks = source.rank_figures();
    r.near_miss = job.near_miss;
    if (check) r.near = find_near_misses(s, job.near_miss, &r.crossing);
    if (gltf) {
      gltf->add(s, labels_of(r, c.provenance, h));
    } else if (parallel) {
      std::vector<std::string> names;
      for (int p = 0; p < source.pieces(); ++p)
        names.push_back(std::filesystem::path(pvtp_piece_path(paths[k], p)).filename().string());
      write_pvtp(names, check.has_value(), paths[k], &outputs);
    } else if (!paths.empty()) {
      write_surface(s, paths[k], &outputs, labels_of(r, c.provenance, h), check ? &r.crossing.lines : nullptr,
                    job.compress);
    }
    if (!paths.empty() && !gltf) {
      if (!pvd.empty())
        steps.push_back({r.isovalue ? *r.isovalue : offsets[k], std::filesystem::path(paths[k]).filename().string()});
    }
    on_section(r);
  }
  if (!pvd.empty()) write_pvd(steps, pvd, &outputs);
  if (gltf) gltf->write(paths[0], &outputs);
  source.before_commit();
  outputs.commit();
}

nlohmann::ordered_json to_json(const SurfaceTopology& t) {
  nlohmann::ordered_json j;
  j["euler"] = t.euler;
  j["components"] = t.components;
  j["watertight"] = t.watertight;
  j["boundary_edges"] = t.boundary_edges;
  j["boundary_curves"] = t.boundary_curves;
  j["oriented"] = t.oriented;
  j["orientable"] = t.orientable;
  return j;
}

nlohmann::ordered_json stages_json(const std::vector<StageTime>& stages) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& st : merge_stages(stages)) j[st.name] = st.ms;
  return j;
}

nlohmann::ordered_json to_json(const SectionReport& r) {
  nlohmann::ordered_json j;
  j["offset"] = r.offset;
  // As every command's JSON has them: the normal as given, four numbers; the field an object.
  j["normal"] = {r.normal.x, r.normal.y, r.normal.z, r.normal.w};
  if (r.isovalue) {
    j["field"] = {{"name", r.field}, {"scale", r.field_scale}};
    j["isovalue"] = *r.isovalue;
  }
  j["tets"] = r.tets;
  j["active_tets"] = r.surface->active_tets.size();
  j["triangles"] = r.surface->num_triangles();
  j["vertices"] = r.surface->num_vertices();
  j.update(to_json(r.topology));
  j["backend"] = r.backend;
  j["device"] = r.device;
  j["ms"] = r.time.median_ms;
  j["ms_min"] = r.time.min_ms;
  j["repeat"] = r.time.repeat;
  if (r.embedded) {
    j["embedded"] = *r.embedded;
    j["self_intersection"] = {{"curves", r.crossing.curves},
                              {"closed", r.crossing.closed},
                              {"length", r.crossing.length},
                              {"segments", r.crossing.lines.num_segments()},
                              {"curve_lengths", r.crossing.curve_length}};
    nlohmann::ordered_json places = nlohmann::ordered_json::array();
    for (const NearMiss& m : r.near)
      places.push_back({{"position", {m.position.x, m.position.y, m.position.z}},
                        {"distance", m.distance},
                        {"mesh_size", m.mesh_size},
                        {"components", {m.component_a, m.component_b}}});
    j["near_misses"] = {{"count", r.near.size()}, {"factor", r.near_miss}, {"places", places}};
  }
  if (!r.stages.empty()) j["stages_ms"] = stages_json(r.stages);
  if (!r.ranks.empty()) {
    nlohmann::ordered_json ranks = nlohmann::ordered_json::array();
    for (const RankFigures& f : r.ranks)
      ranks.push_back({{"rank", f.rank}, {"own_tets", f.own_tets}, {"ghost_tets", f.ghost_tets}, {"cut_tets", f.cut_tets},
                       {"read_s", f.read_s}, {"slice_ms", f.slice_ms}, {"piece_ms", f.piece_ms},
                       {"exchange_ms", f.exchange_ms}, {"merge_ms", f.merge_ms}, {"bytes", f.bytes}});
    j["ranks"] = ranks;
  }
  return j;
}

std::string describe(const SectionReport& r) {
  const SurfaceTopology& top = r.topology;
  std::ostringstream o;
  if (r.isovalue) {
    std::ostringstream v;
    v << *r.isovalue;
    o << r.field << " = " << v.str() << " (offset " << r.offset << ")";
  } else {
    o << "offset " << r.offset;
  }
  o << ": " << r.surface->active_tets.size() << " of " << r.tets << " tetrahedra cut, " << r.surface->num_triangles()
    << " triangles, " << r.surface->num_vertices() << " vertices; Euler characteristic " << top.euler << ", "
    << top.components << " components, "
    << (top.watertight ? "watertight"
        : top.manifold ? "with " + std::to_string(top.boundary_curves) + " boundary curves"
                       : "not watertight")
    << ", "
    << (top.oriented     ? "oriented"
        : top.orientable ? "orientable"
                         : "non-orientable")
    << "; " << std::fixed << std::setprecision(3) << r.time.median_ms << " ms (" << r.backend << ")\n"
    << std::defaultfloat;
  if (r.embedded)
    o << "  "
      << (*r.embedded ? "the complex is embedded: no self-intersection"
                      : "crosses itself along " + std::to_string(r.crossing.curves) + " curves (" +
                            std::to_string(r.crossing.closed) + " closed), length " + std::to_string(r.crossing.length))
      << "; " << r.near.size() << " near misses (components within " << r.near_miss << " mesh sizes)\n";
  return o.str();
}

}  // namespace hs
