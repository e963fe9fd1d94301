// Shared helpers for the test suite: seeds, small complexes, relabelling.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "complex/complex.h"
#include "complex/validate.h"
#include "files/checksum.h"
#include "meshing/description.h"
#include "meshing/mesher.h"
#include "meshing/sphere3.h"
#include "meshing/model.h"

namespace hs::test {

// The seed of seeded tests: 1, or HS_TEST_SEED when set.
inline std::uint64_t seed() {
  const char* s = std::getenv("HS_TEST_SEED");
  return s ? std::strtoull(s, nullptr, 10) : 1;
}

// Meshes of a model, cached per (name, sites, seed) for the whole test run; `make` builds the
// model the first time.
inline const TetComplex& cached_model(const std::string& name, const std::function<Model()>& make, std::int64_t sites,
                                      std::uint64_t s) {
  static std::map<std::tuple<std::string, std::int64_t, std::uint64_t>, std::unique_ptr<TetComplex>> cache;
  auto& slot = cache[{name, sites, s}];
  if (!slot) {
    SiteOptions o;
    o.sites = sites;
    o.seed = s;
    slot = std::make_unique<TetComplex>(mesh_model(make(), o));
  }
  return *slot;
}

// A shipped description file (mesh/models/NAME) meshed, cached like cached_model.
inline const TetComplex& described(const std::string& name, std::int64_t sites, std::uint64_t s = seed()) {
  return cached_model("mesh/models/" + name,
                      [&] { return load_model_description(std::string(HS_SOURCE_DIR) + "/mesh/models/" + name); },
                      sites, s);
}

// torus3 (a = 4, b = 2) and klein3 (the Klein bottle times a circle).
// The version 1 writer as it was (48-byte header, checksum64, adj and pmt): the old files a
// user still has.
inline std::vector<char> version1_bytes(const TetComplex& c) {
  std::vector<char> body(c.provenance.begin(), c.provenance.end());
  const auto append = [&](const void* p, std::size_t n) {
    body.insert(body.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n);
  };
  append(c.position.data(), 16 * c.position.size());
  if (c.has_param()) append(c.param.data(), 12 * c.param.size());
  append(c.normal4.data(), 16 * c.normal4.size());
  append(c.tet_vertices.data(), 4 * c.tet_vertices.size());
  append(c.adj.data(), 4 * c.adj.size());
  append(c.pmt.data(), c.pmt.size());
  std::vector<char> out(48, 0);
  const std::uint32_t version = 1, flags = (c.has_param() ? 1u : 0u) | 2u | (c.exact_normals ? 4u : 0u);
  const std::uint64_t V = c.position.size(), T = c.tet_vertices.size() / 4;
  const std::uint32_t prov = static_cast<std::uint32_t>(c.provenance.size()), field = 0;
  const std::uint64_t sum = checksum64(body.data(), body.size());
  std::memcpy(out.data(), "HSLCPLX", 8);
  std::memcpy(out.data() + 8, &version, 4);
  std::memcpy(out.data() + 12, &flags, 4);
  std::memcpy(out.data() + 16, &V, 8);
  std::memcpy(out.data() + 24, &T, 8);
  std::memcpy(out.data() + 32, &prov, 4);
  std::memcpy(out.data() + 36, &field, 4);
  std::memcpy(out.data() + 40, &sum, 8);
  out.insert(out.end(), body.begin(), body.end());
  return out;
}

inline const TetComplex& torus3(std::int64_t sites, std::uint64_t s = seed()) {
  return cached_model("torus3", [] { return make_torus3(); }, sites, s);
}
inline const TetComplex& klein3(std::int64_t sites, std::uint64_t s = seed()) {
  return cached_model("klein3", [] { return make_klein3(); }, sites, s);
}

inline const TetComplex& graph3(std::int64_t sites, std::uint64_t s = seed()) {
  return cached_model("graph3", [] { return make_graph3(); }, sites, s);
}
inline const TetComplex& sphere3(int level) {
  static std::map<int, std::unique_ptr<TetComplex>> cache;
  auto& slot = cache[level];
  if (!slot) slot = std::make_unique<TetComplex>(make_sphere3(level));
  return *slot;
}

// Renames the labels of tetrahedron t: old label i becomes label q[i]. Gluings on both sides
// are updated, so the complex stays valid; an odd q reverses t's orientation.
inline void relabel(TetComplex& c, std::int64_t t, Perm q) {
  std::int32_t v[4], adj[4];
  Perm pmt[4];
  const Perm qi = q.inverse();
  for (int i = 0; i < 4; ++i) {
    v[q[i]] = c.tet_vertices[4 * t + i];
    adj[q[i]] = c.adj[4 * t + i];
    pmt[q[i]] = c.pmt[4 * t + i] * qi;
  }
  for (int i = 0; i < 4; ++i) {
    c.tet_vertices[4 * t + i] = v[i];
    c.adj[4 * t + i] = adj[i];
    c.pmt[4 * t + i] = pmt[i];
  }
  for (int i = 0; i < 4; ++i) {
    const std::int32_t u = adj[i];
    if (u < 0 || u == t) continue;
    const int back = pmt[i][i];
    c.pmt[4 * u + back] = q * c.pmt[4 * u + back];
  }
}

// The zoo every parameterized test runs over: closed and orientable (torus3 at several sizes and
// seeds, the 3-sphere at several levels), non-orientable (klein3) and bounded (graph3: a ball;
// the thickened torus: T^2 x I). A test that assumes a closed or orientable complex says so
// (TetComplex's own flags), so each branch of the engine, the routing and the parity meets one.
struct ZooCase {
  std::string name;
  std::function<const TetComplex&()> get;
  // What the mathematics says of it: closed (no boundary), orientable, Euler characteristic.
  bool closed = true, orientable = true;
  int euler = 0;
};
inline void PrintTo(const ZooCase& c, std::ostream* os) { *os << c.name; }
inline std::vector<ZooCase> zoo() {
  return {{"torus3_1000", [] { return std::cref(torus3(1000)); }},
          {"torus3_2000", [] { return std::cref(torus3(2000)); }},
          {"torus3_paper_6500", [] { return std::cref(torus3(6500)); }},
          {"torus3_2000_seed7", [] { return std::cref(torus3(2000, seed() + 6)); }},
          {"sphere3_level0", [] { return std::cref(sphere3(0)); }},
          {"sphere3_level1", [] { return std::cref(sphere3(1)); }},
          {"sphere3_level2", [] { return std::cref(sphere3(2)); }},
          {"sphere3_level3", [] { return std::cref(sphere3(3)); }},
          {"klein3_2000", [] { return std::cref(klein3(2000)); }, true, false, 0},  // K x S^1
          {"graph3_2000", [] { return std::cref(graph3(2000)); }, false, true, 1},  // a ball
          {"thick_torus_2000", [] { return std::cref(described("thick_torus.toml", 2000)); }, false, true, 0}};  // T^2 x I
}

}  // namespace hs::test
