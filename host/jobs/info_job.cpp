#include "jobs/info_job.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

#include "complex/complex_file.h"
#include "complex/trusted_file.h"
#include "files/atomic_file.h"
#include "engine/resident.h"

namespace hs {

ComplexSummary summarize_complex(const std::string& file, bool selfcheck, Backend backend) {
  ComplexSummary s;
  s.file = file;
  s.complex = ComplexFile::open(file);
  // The complex with its own arrays only where something below needs it.
  std::optional<TetComplex> c;
  const auto complex = [&]() -> const TetComplex& {
    if (!c) c = s.complex.to_complex();
    return *c;
  };
  if (const auto v = remembered_validation(s.complex)) {
    s.validation = *v;
    s.validation_remembered = true;
  } else {
    s.validation = validate(s.complex.arrays());
    remember_validation(s.complex, s.validation);
  }
  s.bytes_per_tet = device_bytes_per_tet(s.complex.num_vertices(), s.complex.num_tets());
  s.slice_peak_bytes = double(s.complex.file_bytes()) + slice_working_bytes(s.complex.num_vertices(), s.complex.num_tets());
  const auto remembered = s.validation.ok ? remembered_fact(s.complex, "quality") : std::nullopt;
  const auto quality = remembered ? quality_from_json(nlohmann::json::parse(*remembered, nullptr, false)) : std::nullopt;
  if (quality) {
    s.quality = *quality;
  } else if (s.validation.ok || check_structure(complex()).ok) {
    s.quality = measure_quality(complex());
    if (s.validation.ok) remember_fact(s.complex, "quality", to_json(s.quality).dump());
  }
  c.reset();
  if (selfcheck && s.validation.ok) {
    EngineOptions o;
    o.backend = backend;
    std::unique_ptr<Engine> engine = make_engine(s.complex, o);
    s.check = run_selfcheck(*engine);
  }
  return s;
}

std::optional<MeshQuality> quality_from_json(const nlohmann::json& j) {
  try {
    const auto num = [&](const char* k) {
      const nlohmann::json& x = j.at(k);
      return x.is_null() ? INFINITY : x.get<double>();
    };
    MeshQuality q;
    q.min_dihedral = num("dihedral_min_deg");
    q.p1_dihedral = num("dihedral_p1_deg");
    q.below_10 = num("share_dihedral_below_10");
    q.below_5 = num("share_dihedral_below_5");
    q.radius_edge_median = num("radius_edge_median");
    q.radius_edge_p99 = num("radius_edge_p99");
    q.radius_edge_max = num("radius_edge_max");
    q.edge_min = num("edge_min");
    q.edge_max = num("edge_max");
    return q;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

nlohmann::ordered_json to_json(const ComplexSummary& s) {
  const ComplexFile& c = s.complex;
  const Topology& t = s.validation.topology;
  nlohmann::ordered_json j;
  j["file"] = s.file;
  j["provenance"] = c.provenance();
  j["vertices"] = t.vertices;
  j["edges"] = t.edges;
  j["facets"] = t.facets;
  j["tets"] = t.tets;
  j["euler"] = t.euler;
  j["closed"] = t.closed;
  j["orientable"] = t.orientable;
  if (!t.orientable) {
    // A loop of tetrahedra, each glued to the next (and the last to the first), around which
    // orientation reverses; at most 64 of them listed.
    j["orientation_loop_length"] = t.orientation_loop.size();
    j["orientation_loop"] = std::vector<std::int64_t>(
        t.orientation_loop.begin(), t.orientation_loop.begin() + std::min<std::size_t>(64, t.orientation_loop.size()));
  }
  j["oriented"] = t.oriented;
  j["manifold"] = t.manifold;
  j["boundary_facets"] = t.boundary_facets;
  j["boundary_euler"] = t.boundary_euler;
  j["edge_degree"] = {{"min", t.min_edge_degree}, {"mean", t.mean_edge_degree}, {"max", t.max_edge_degree}};
  j["bytes_per_tet"] = s.bytes_per_tet;
  j["file_bytes"] = c.file_bytes();
  j["file_version"] = c.version_read();
  j["slice_peak_mib"] = s.slice_peak_bytes / (1024.0 * 1024.0);
  j["validated_before"] = s.validation_remembered;
  j["quality"] = to_json(s.quality);
  j["has_param"] = c.has_param();
  if (c.is_graph()) j["field"] = {{"name", c.field_name()}, {"scale", c.field_scale()}};
  j["zero_normals"] = t.zero_normals;
  if (s.check) {
    j["embedded"] = s.check->embedded();
    j["double_point_pairs"] = s.check->pairs.size();
  }
  j["valid"] = s.validation.ok;
  j["error"] = s.validation.error;
  return j;
}

std::string describe(const ComplexSummary& s) {
  const ComplexFile& c = s.complex;
  const Validation& v = s.validation;
  const Topology& t = v.topology;
  std::ostringstream o;
  o << s.file << ": " << c.provenance() << "\n"
    << "  vertices " << t.vertices << ", edges " << t.edges << ", facets " << t.facets << ", tetrahedra " << t.tets
    << "\n"
    << "  Euler characteristic " << t.euler << "; " << (t.closed ? "closed" : "with boundary") << " ("
    << t.boundary_facets << " boundary facets"
    << (t.closed ? std::string() : ", boundary Euler characteristic " + std::to_string(t.boundary_euler)) << "); "
    << (t.orientable ? "orientable" : "non-orientable") << ", "
    << (t.oriented ? "consistently oriented" : "not consistently oriented") << "; "
    << (t.manifold ? "a 3-manifold" : "not a 3-manifold") << "\n"
    << "  edge degree min " << t.min_edge_degree << ", mean " << std::fixed << std::setprecision(3)
    << t.mean_edge_degree << ", max " << t.max_edge_degree << "\n"
    << "  resident " << std::setprecision(1) << s.bytes_per_tet << " bytes per tetrahedron (the file's own: "
    << std::setprecision(0) << double(c.file_bytes()) / (1024.0 * 1024.0) << " MiB, version " << c.version_read()
    << "); a slice holds about " << s.slice_peak_bytes / (1024.0 * 1024.0)
    << " MiB at its peak, and PoCL about 77 MB more where the OpenCL path starts\n"
    << "  " << describe(s.quality) << "\n"
    << "  " << (v.ok ? "valid: every invariant holds" : "INVALID: " + v.error)
    << (s.validation_remembered ? " (validated before: these bytes are in the cache of validated files)" : "") << "\n";
  if (!t.orientable) {
    o << "  orientation reverses around a loop of " << t.orientation_loop.size() << " tetrahedra:";
    for (std::size_t k = 0; k < std::min<std::size_t>(12, t.orientation_loop.size()); ++k)
      o << " " << t.orientation_loop[k];
    o << (t.orientation_loop.size() > 12 ? " ...\n" : "\n");
  }
  if (c.is_graph())
    o << "  the graph of the field '" << c.field_name() << "' scaled by " << std::defaultfloat << c.field_scale()
      << ": the isosurface " << c.field_name() << " = f is the section w = " << c.field_scale() << " f\n";
  if (t.zero_normals > 0) o << "  " << t.zero_normals << " vertices have a zero-length 4-normal\n";
  if (s.check)
    o << "  "
      << (s.check->embedded() ? "embedded in R^4 (no two tetrahedra without a common vertex meet)"
                              : "immersed: " + std::to_string(s.check->pairs.size()) +
                                    " pairs of tetrahedra meet (hyperslice selfcheck for the double points)")
      << "\n";
  return o.str();
}

nlohmann::ordered_json to_json(const MeshQuality& q) {
  // A degenerate tetrahedron's ratio is infinite: null in JSON.
  const auto finite = [](double x) -> nlohmann::ordered_json {
    if (!std::isfinite(x)) return nullptr;
    return x;
  };
  nlohmann::ordered_json j;
  j["dihedral_min_deg"] = q.min_dihedral;
  j["dihedral_p1_deg"] = q.p1_dihedral;
  j["share_dihedral_below_10"] = q.below_10;
  j["share_dihedral_below_5"] = q.below_5;
  j["radius_edge_median"] = finite(q.radius_edge_median);
  j["radius_edge_p99"] = finite(q.radius_edge_p99);
  j["radius_edge_max"] = finite(q.radius_edge_max);
  j["edge_min"] = q.edge_min;
  j["edge_max"] = q.edge_max;
  return j;
}

std::string describe(const MeshQuality& q) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << "shape in R^4: smallest dihedral angle " << q.min_dihedral
    << " deg (1st percentile " << q.p1_dihedral << "; " << std::setprecision(1) << 100.0 * q.below_10
    << " % of tetrahedra below 10 deg, " << 100.0 * q.below_5 << " % below 5), radius-edge ratio median "
    << std::setprecision(2) << q.radius_edge_median << ", 99th percentile " << q.radius_edge_p99 << ", largest "
    << q.radius_edge_max << "; edges " << std::setprecision(3) << q.edge_min << " .. " << q.edge_max;
  return o.str();
}

nlohmann::ordered_json validation_json(const std::string& file, const Validation& v) {
  nlohmann::ordered_json j;
  j["file"] = file;
  j["valid"] = v.ok;
  j["error"] = v.error;
  j["tet"] = v.tet;
  j["facet"] = v.facet;
  j["zero_normals"] = v.topology.zero_normals;
  return j;
}

UpgradeReport upgrade_complex_file(const std::string& file, const std::string& output) {
  UpgradeReport r;
  r.file = file;
  r.output = output.empty() ? file : output;
  if (!output.empty()) check_output_path(output);
  const ComplexFile f = ComplexFile::open(file);
  r.version_read = f.version_read();
  struct stat st {};
  if (::stat(file.c_str(), &st) == 0) r.bytes_read = static_cast<std::uint64_t>(st.st_size);
  if (r.version_read == kComplexFileVersion && output.empty()) return r;
  write_output(r.output, [&](std::ostream& o) {
    o.write(reinterpret_cast<const char*>(f.data()), static_cast<std::streamsize>(f.file_bytes()));
  }, nullptr);
  r.version_written = kComplexFileVersion;
  r.bytes_written = f.file_bytes();
  return r;
}

nlohmann::ordered_json to_json(const UpgradeReport& r) {
  nlohmann::ordered_json j;
  j["file"] = r.file;
  j["output"] = r.output;
  j["version_read"] = r.version_read;
  j["version_written"] = r.version_written;
  j["bytes_read"] = r.bytes_read;
  j["bytes_written"] = r.bytes_written;
  return j;
}

std::string describe(const UpgradeReport& r) {
  if (r.version_written == 0)
    return r.file + ": already version " + std::to_string(r.version_read) + ", nothing to do";
  return r.file + ": version " + std::to_string(r.version_read) + " (" + std::to_string(r.bytes_read) + " bytes) -> " +
         r.output + ": version " + std::to_string(r.version_written) + " (" + std::to_string(r.bytes_written) +
         " bytes)";
}

nlohmann::ordered_json unreadable_json(const std::string& file, const std::string& error) {
  nlohmann::ordered_json j;
  j["file"] = file;
  j["valid"] = false;
  j["error"] = error;
  return j;
}

}  // namespace hs
