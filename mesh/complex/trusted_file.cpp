#include "complex/trusted_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>

#include "files/atomic_file.h"

namespace hs {

namespace {

std::mutex policy_mutex;
TrustPolicy policy;

bool no_cache_by_environment() {
  const char* v = std::getenv("HYPERSLICE_NO_CACHE");
  return v && std::string(v) == "1";
}

// Makes `dir` and its parents (0700 for the ones made here); whether it exists as a folder.
bool make_dirs(const std::string& dir) {
  if (dir.empty()) return false;
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) return S_ISDIR(st.st_mode);
  const std::size_t slash = dir.find_last_of('/');
  if (slash != std::string::npos && slash > 0 && !make_dirs(dir.substr(0, slash))) return false;
  return ::mkdir(dir.c_str(), 0700) == 0 || errno == EEXIST;
}

// A folder whose entries may be trusted: the user's own, writable by nobody else.
bool trusted_dir(const std::string& dir) {
  struct stat st {};
  return ::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && st.st_uid == ::geteuid() &&
         (st.st_mode & (S_IWGRP | S_IWOTH)) == 0;
}

std::string entry_path(const Digest& key) {
  const std::string dir = validation_cache_dir();
  if (dir.empty()) return {};
  return dir + "/" + to_hex(key) + "-r" + std::to_string(kValidationRules) + ".json";
}
std::string entry_path(const ComplexFile& f) { return entry_path(f.key()); }

// The entry of the file with this key; with `trusting`, none when the policy says revalidate.
std::optional<nlohmann::json> read_entry(const Digest& key, bool trusting = true) {
  const TrustPolicy p = trust_policy();
  if (!p.use_cache || (trusting && p.revalidate)) return std::nullopt;
  const std::string path = entry_path(key);
  if (path.empty() || !trusted_dir(validation_cache_dir())) return std::nullopt;
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != ::geteuid() || st.st_size > (1 << 20))
    return std::nullopt;
  std::ifstream in(path);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("key", std::string()) != to_hex(key)) return std::nullopt;
  return j;
}
std::optional<nlohmann::json> read_entry(const ComplexFile& f, bool trusting = true) { return read_entry(f.key(), trusting); }

void write_entry(const ComplexFile& f, const nlohmann::json& j) {
  if (!trust_policy().use_cache) return;
  const std::string dir = validation_cache_dir();
  if (!make_dirs(dir) || !trusted_dir(dir)) return;
  try {
    write_output(entry_path(f), [&](std::ostream& o) { o << j.dump() << '\n'; }, nullptr);
  } catch (const Error&) {
    // A cache that cannot be written only costs the next command a validation.
  }
}

nlohmann::json to_json(const Topology& t) {
  return {{"vertices", t.vertices}, {"edges", t.edges}, {"facets", t.facets}, {"tets", t.tets},
          {"boundary_facets", t.boundary_facets}, {"euler", t.euler}, {"boundary_vertices", t.boundary_vertices},
          {"boundary_euler", t.boundary_euler}, {"closed", t.closed}, {"orientable", t.orientable},
          {"orientation_loop", t.orientation_loop}, {"oriented", t.oriented}, {"manifold", t.manifold},
          {"min_edge_degree", t.min_edge_degree}, {"max_edge_degree", t.max_edge_degree},
          {"mean_edge_degree", t.mean_edge_degree}, {"edge_degree_sum", t.edge_degree_sum},
          {"zero_normals", t.zero_normals}};
}

std::optional<Topology> topology_from(const nlohmann::json& j) {
  try {
    Topology t;
    t.vertices = j.at("vertices");
    t.edges = j.at("edges");
    t.facets = j.at("facets");
    t.tets = j.at("tets");
    t.boundary_facets = j.at("boundary_facets");
    t.euler = j.at("euler");
    t.boundary_vertices = j.at("boundary_vertices");
    t.boundary_euler = j.at("boundary_euler");
    t.closed = j.at("closed");
    t.orientable = j.at("orientable");
    t.orientation_loop = j.at("orientation_loop").get<std::vector<std::int64_t>>();
    t.oriented = j.at("oriented");
    t.manifold = j.at("manifold");
    t.min_edge_degree = j.at("min_edge_degree");
    t.max_edge_degree = j.at("max_edge_degree");
    t.mean_edge_degree = j.at("mean_edge_degree");
    t.edge_degree_sum = j.at("edge_degree_sum");
    t.zero_normals = j.at("zero_normals");
    return t;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace

void set_trust_policy(const TrustPolicy& p) {
  std::lock_guard<std::mutex> lock(policy_mutex);
  policy = p;
}

TrustPolicy trust_policy() {
  std::lock_guard<std::mutex> lock(policy_mutex);
  TrustPolicy p = policy;
  if (no_cache_by_environment()) p.use_cache = false;
  return p;
}

std::string validation_cache_dir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && xdg[0] == '/') return std::string(xdg) + "/hyperslice/validated";
  const char* home = std::getenv("HOME");
  if (home && home[0] == '/') return std::string(home) + "/.cache/hyperslice/validated";
  return {};
}

std::optional<Validation> remembered_validation(const ComplexFile& f) {
  return remembered_validation(f.key(), f.num_vertices(), f.num_tets());
}

std::optional<Validation> remembered_validation(const Digest& key, std::int64_t vertices, std::int64_t tets) {
  const auto entry = read_entry(key);
  if (!entry || !entry->contains("validation")) return std::nullopt;
  const auto top = topology_from(entry->at("validation"));
  // The counts must be this file's: an entry is keyed by the digest, so they are unless the
  // cache was tampered with; then the file is validated again.
  if (!top || top->tets != tets || top->vertices != vertices) return std::nullopt;
  Validation v;
  v.topology = *top;
  return v;
}

void remember_validation(const ComplexFile& f, const Validation& v) {
  if (!v.ok) return;
  // Facts remembered before are of the same bytes (the key names them): kept.
  nlohmann::json j = read_entry(f, false).value_or(nlohmann::json::object());
  j["key"] = to_hex(f.key());
  j["rules"] = kValidationRules;
  j["validation"] = to_json(v.topology);
  write_entry(f, j);
}

TrustedFile open_valid_complex(const std::string& path, ComplexFile::Arrays arrays) {
  TrustedFile t{ComplexFile::open(path, arrays), {}, false, 0.0};
  if (const auto v = remembered_validation(t.file)) {
    t.validation = *v;
    t.cached = true;
    return t;
  }
  const auto start = std::chrono::steady_clock::now();
  t.validation = validate(t.file.arrays());
  t.validate_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!t.validation.ok) throw FileError(path, "not a valid complex: " + t.validation.error);
  remember_validation(t.file, t.validation);
  return t;
}

std::optional<std::string> remembered_fact(const ComplexFile& f, const std::string& name) {
  const auto entry = read_entry(f);
  if (!entry || !entry->contains("validation") || !entry->contains(name)) return std::nullopt;
  return entry->at(name).dump();
}

void remember_fact(const ComplexFile& f, const std::string& name, const std::string& json_text) {
  const nlohmann::json value = nlohmann::json::parse(json_text, nullptr, false);
  if (value.is_discarded()) return;
  auto entry = read_entry(f, false);
  if (!entry || !entry->contains("validation")) return;  // only beside a validation
  (*entry)[name] = value;
  write_entry(f, *entry);
}

}  // namespace hs
