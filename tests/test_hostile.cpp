// Hostile and unlucky complexes: files built to look valid (correct checksum, ids in range,
// wrong topology or geometry), made from real complexes by the tests. Each is saved (so the
// checksum is recomputed), loaded, and then:
//  - the trust boundary (load_valid_complex) refuses it, naming what is wrong; and
//  - the engine, given it directly as a library user might, either refuses it with
//    std::invalid_argument or slices it on both paths without leaving its arrays, into the
//    same triangles.
// Valid complexes that strain the engine (an edge of degree 5,000) slice watertight.
// Seeded (HS_TEST_SEED); run under the sanitizers by scripts/sanitize.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "files/checksum.h"
#include "complex/complex_file.h"
#include "complex/gluing.h"
#include "complex/normals.h"
#include "complex/validate.h"
#include "engine/engine.h"
#include "meshing/rng.h"
#include "test_support.h"

namespace hs {
namespace {

namespace fs = std::filesystem;

std::string tmp(const std::string& name) {
  fs::create_directories(HS_TEST_TMP);
  return std::string(HS_TEST_TMP) + "/hostile-" + name;
}

// Saved and loaded again: what a command would read from such a file.
TetComplex through_file(const TetComplex& c, const std::string& name) {
  const std::string path = tmp(name + ".hsc");
  save_complex(c, path);
  return load_complex(path);
}

// The engine on a complex nobody validated: a clean refusal, or safe slices that agree.
// Returns whether it sliced.
bool engine_is_safe(const TetComplex& c, const std::string& what) {
  std::unique_ptr<Engine> serial, opencl;
  try {
    serial = make_engine(c, {Backend::Serial});
  } catch (const std::invalid_argument&) {
    EXPECT_THROW(make_engine(c, {Backend::OpenCL}), std::invalid_argument) << what;
    return false;
  }
  opencl = make_engine(c, {Backend::OpenCL});
  for (double d : {-0.7, -0.2, 0.13, 0.5, 1.4}) {
    const Hyperplane h = Hyperplane::make({0.2, -0.3, 0.4, 0.85}, d);
    Surface a, b;
    serial->slice(h, a);
    opencl->slice(h, b);
    EXPECT_EQ(a.triangles, b.triangles) << what << " at " << d;
    EXPECT_EQ(a.active_tets, b.active_tets) << what << " at " << d;
    EXPECT_NO_THROW(analyze(a)) << what;
  }
  return true;
}

struct Hostile {
  std::string name;
  std::function<void(TetComplex&, Rng&)> corrupt;
  std::string says;  // part of the refusal
};

std::vector<Hostile> hostile_classes() {
  return {
      {"tet glued to itself",
       [](TetComplex& c, Rng& r) {
         const std::int64_t t = static_cast<std::int64_t>(r.uniform(0, double(c.num_tets() - 1)));
         c.adj[4 * t + 1] = static_cast<std::int32_t>(t);
       },
       "tetrahedron"},
      {"every gluing the identity", [](TetComplex& c, Rng&) { std::fill(c.pmt.begin(), c.pmt.end(), Perm()); },
       "tetrahedron"},
      {"one gluing byte changed",
       [](TetComplex& c, Rng& r) {
         const std::size_t k = static_cast<std::size_t>(r.uniform(0, double(c.pmt.size() - 1)));
         c.pmt[k] = c.pmt[k] * Perm::transposition(0, 1);
       },
       "tetrahedron"},
      {"two labels of a tetrahedron swapped",
       [](TetComplex& c, Rng& r) {
         const std::int64_t t = static_cast<std::int64_t>(r.uniform(0, double(c.num_tets() - 1)));
         std::swap(c.tet_vertices[4 * t], c.tet_vertices[4 * t + 1]);
       },
       "tetrahedron"},
      {"all adjacencies to tetrahedron 0", [](TetComplex& c, Rng&) { std::fill(c.adj.begin(), c.adj.end(), 0); },
       "tetrahedron"},
      {"a repeated vertex",
       [](TetComplex& c, Rng& r) {
         const std::int64_t t = static_cast<std::int64_t>(r.uniform(0, double(c.num_tets() - 1)));
         c.tet_vertices[4 * t + 2] = c.tet_vertices[4 * t + 3];
       },
       "repeats vertex"},
      {"a replaced vertex",
       [](TetComplex& c, Rng& r) {
         const std::int64_t t = static_cast<std::int64_t>(r.uniform(0, double(c.num_tets() - 1)));
         std::int32_t v = c.tet_vertices[4 * t];
         while (v == c.tet_vertices[4 * t] || v == c.tet_vertices[4 * t + 1] || v == c.tet_vertices[4 * t + 2] ||
                v == c.tet_vertices[4 * t + 3])
           v = static_cast<std::int32_t>(r.uniform(0, double(c.num_vertices() - 1)));
         c.tet_vertices[4 * t] = v;
       },
       "tetrahedron"},
      {"a NaN coordinate", [](TetComplex& c, Rng&) { c.position[3].y = std::nanf(""); }, "not finite"},
      {"an infinite coordinate", [](TetComplex& c, Rng&) { c.position[5].w = INFINITY; }, "not finite"},
      {"a NaN 4-normal", [](TetComplex& c, Rng&) { c.normal4[7].x = std::nanf(""); }, "normal4 is not finite"},
      {"no tetrahedra",
       [](TetComplex& c, Rng&) {
         c.tet_vertices.clear();
         c.adj.clear();
         c.pmt.clear();
       },
       "no tetrahedra"},
  };
}

TEST(Hostile, EveryClassIsRefusedAtTheBoundaryAndTheEngineStaysSafe) {
  const std::vector<const TetComplex*> bases{&test::torus3(2000), &test::sphere3(2)};
  int variants = 0, refused = 0, sliced_safely = 0;
  for (const Hostile& h : hostile_classes()) {
    Rng rng(test::seed() * 7919 + 17);
    for (std::size_t b = 0; b < bases.size(); ++b)
      for (int rep = 0; rep < 3; ++rep) {
        TetComplex c = *bases[b];
        h.corrupt(c, rng);
        const std::string name = h.name + " " + std::to_string(b) + "." + std::to_string(rep);
        const std::string path = tmp("class.hsc");
        save_complex(c, path);
        ++variants;
        try {
          load_valid_complex(path);
          ADD_FAILURE() << name << ": accepted by the trust boundary";
        } catch (const FileError& e) {
          ++refused;
          EXPECT_NE(std::string(e.what()).find(h.says), std::string::npos) << name << ": " << e.what();
          EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << name << ": " << e.what();
        }
        sliced_safely += engine_is_safe(load_complex(path), name) ? 1 : 0;
      }
  }
  EXPECT_EQ(refused, variants);
  RecordProperty("variants", variants);
  RecordProperty("engine_refused", variants - sliced_safely);
  RecordProperty("engine_sliced_safely", sliced_safely);
}

// Seeded random damage to the arrays, the checksum recomputed: whatever the engine accepts it
// slices safely and alike on both paths, and what validate() accepts slices watertight.
TEST(Hostile, RandomDamageIsRefusedOrSlicedSafely) {
  Rng rng(test::seed() * 104729 + 3);
  const TetComplex& base = test::sphere3(2);
  int sliced = 0, refused_by_engine = 0;
  for (int k = 0; k < 60; ++k) {
    TetComplex c = base;
    const int edits = 1 + static_cast<int>(rng.uniform(0, 3.99));
    for (int e = 0; e < edits; ++e) {
      const std::size_t i = static_cast<std::size_t>(rng.uniform(0, double(c.adj.size() - 1)));
      switch (static_cast<int>(rng.uniform(0, 3.99))) {
        case 0: c.adj[i] = static_cast<std::int32_t>(rng.uniform(-1, double(c.num_tets() - 1))); break;
        case 1: c.pmt[i] = Perm::from_index(static_cast<unsigned>(rng.uniform(0, 23.99))); break;
        case 2: c.tet_vertices[i] = static_cast<std::int32_t>(rng.uniform(0, double(c.num_vertices() - 1))); break;
        default: c.position[i % c.position.size()][static_cast<int>(rng.uniform(0, 3.99))] += 0.3f; break;
      }
    }
    const TetComplex loaded = through_file(c, "random");
    const Validation v = validate(loaded);
    if (engine_is_safe(loaded, "random damage " + std::to_string(k))) ++sliced;
    else ++refused_by_engine;
    if (v.ok) {  // a move of a position keeps a valid complex: its sections stay closed
      auto e = make_engine(loaded, {Backend::OpenCL});
      Surface s;
      e->slice(Hyperplane::make({0.2, -0.3, 0.4, 0.85}, 0.13), s);
      EXPECT_TRUE(analyze(s).watertight) << k;
    }
  }
  EXPECT_GT(refused_by_engine, 0);
  RecordProperty("sliced", sliced);
  RecordProperty("refused_by_engine", refused_by_engine);
}

// The 3-sphere as the join of a triangle and an n-gon in orthogonal planes (the boundary of
// their convex hull): the three edges of the triangle have degree n. validate() accepts it,
// and with n = 5,000 (beyond any fixed bound of the router) both paths slice it watertight.
TetComplex join_of_cycles(int m, int n) {
  TetComplex c;
  c.provenance = "join of a " + std::to_string(m) + "-gon and a " + std::to_string(n) + "-gon";
  for (int i = 0; i < m; ++i)
    c.position.emplace_back(std::cos(2 * M_PI * i / m), std::sin(2 * M_PI * i / m), 0.0f, 0.0f);
  for (int j = 0; j < n; ++j)
    c.position.emplace_back(0.0f, 0.0f, std::cos(2 * M_PI * j / n), std::sin(2 * M_PI * j / n));
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      c.tet_vertices.insert(c.tet_vertices.end(), {i, (i + 1) % m, m + j, m + (j + 1) % n});
  glue_by_points(c, c.tet_vertices, neighbours_by_points(c.tet_vertices));
  orient_by_search(c);
  compute_vertex_normals(c);
  return c;
}

TEST(Hostile, AnEdgeOfDegreeFiveThousandSlicesWatertightOnBothPaths) {
  const TetComplex c = through_file(join_of_cycles(3, 5000), "join");
  const Validation v = validate(c);
  ASSERT_TRUE(v.ok) << v.error;
  EXPECT_EQ(v.topology.max_edge_degree, 5000);
  auto serial = make_engine(c, {Backend::Serial});
  auto opencl = make_engine(c, {Backend::OpenCL});
  // Through the triangle's plane: every cut crosses the three long rings' edges.
  for (double d : {0.05, 0.2, 0.45}) {
    const Hyperplane h = Hyperplane::make({0.9, 0.2, 0.1, 0.05}, d);
    Surface a, b;
    serial->slice(h, a);
    opencl->slice(h, b);
    ASSERT_GT(a.num_triangles(), 0u);
    EXPECT_EQ(a.triangles, b.triangles);
    const SurfaceTopology top = analyze(b);
    EXPECT_TRUE(top.watertight) << d;
    EXPECT_TRUE(top.oriented) << d;
    EXPECT_EQ(top.euler, 2) << d;  // a section of the 3-sphere by a hyperplane through it
    EXPECT_EQ(top.components, 1) << d;
  }
}

// The checksum (version 1) or digest (version 2) of crafted bytes fixed up, as the fuzz target
// does, so that they reach the checks they mean to.
void reseal(std::vector<char>& bytes) {
  std::uint32_t version = 0;
  if (bytes.size() >= 12) std::memcpy(&version, bytes.data() + 8, 4);
  if (version == 2 && bytes.size() >= 128) {
    reseal_complex_file(bytes.data(), bytes.size());
  } else if (bytes.size() >= 48) {
    const std::uint64_t sum = checksum64(bytes.data() + 48, bytes.size() - 48);
    std::memcpy(bytes.data() + 40, &sum, sizeof sum);
  }
}

// Inputs the fuzzer found (tests/fuzz/regressions), run as the fuzz target runs them: the
// checksum fixed up, parsed, validated, sliced by both paths; a complex validate() accepts as
// closed must slice watertight.
TEST(Hostile, FuzzFindingsStayFixed) {
  int inputs = 0;
  for (const auto& entry : fs::directory_iterator(std::string(HS_SOURCE_DIR) + "/tests/fuzz/regressions")) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
    ++inputs;
    reseal(bytes);
    TetComplex c;
    try {
      c = parse_complex(entry.path().string(), bytes.data(), bytes.size());
    } catch (const FileError&) {
      continue;
    }
    const Validation v = validate(c);
    engine_is_safe(c, entry.path().filename().string());
    if (!v.ok) continue;
    auto e = make_engine(c, {Backend::Serial});
    Surface s;
    for (double d : {-0.3, 0.1, 0.6}) {
      e->slice(Hyperplane::make({0.2, -0.3, 0.4, 0.85}, d), s);
      EXPECT_TRUE(!v.topology.closed || analyze(s).watertight) << entry.path() << " at " << d;
    }
  }
  EXPECT_GE(inputs, 1);
}

TEST(Hostile, TwoFacetsWithTheSameVerticesAreRefused) {
  std::ifstream in(std::string(HS_SOURCE_DIR) + "/tests/fuzz/regressions/facets-with-the-same-vertices.bin",
                   std::ios::binary);
  std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
  ASSERT_GT(bytes.size(), 48u);
  reseal(bytes);
  const Validation v = validate(parse_complex("finding", bytes.data(), bytes.size()));
  EXPECT_FALSE(v.ok);
  EXPECT_NE(v.error.find("simplicial"), std::string::npos) << v.error;
}

TEST(Hostile, ZeroLengthNormalsAreReportedNotRefused) {
  TetComplex c = test::sphere3(1);
  c.normal4[2] = glm::vec4(0.0f);
  const Validation v = validate(c);
  EXPECT_TRUE(v.ok) << v.error;
  EXPECT_EQ(v.topology.zero_normals, 1);
}

TEST(Hostile, ReservedHeaderFieldAndNonRegularFilesAreRefused) {
  const std::string path = tmp("reserved.hsc");
  save_complex(test::sphere3(1), path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[100] = 1;  // in the header's reserved bytes (88..127)
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  try {
    load_complex(path);
    FAIL() << "a nonzero reserved field was accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("reserved"), std::string::npos) << e.what();
  }
  try {
    load_complex(HS_TEST_TMP);
    FAIL() << "a directory was accepted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

TEST(Hostile, ProvenanceComesBackAsValidUtf8) {
  EXPECT_EQ(sanitized_utf8("torus3 a=4"), "torus3 a=4");
  EXPECT_EQ(sanitized_utf8("caf\xC3\xA9"), "caf\xC3\xA9");
  EXPECT_EQ(sanitized_utf8("bad \xFF end"), "bad \xEF\xBF\xBD end");
  EXPECT_EQ(sanitized_utf8("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // an overlong '/'
  EXPECT_EQ(sanitized_utf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  EXPECT_EQ(sanitized_utf8("a\x1b[31mb"), "a\xEF\xBF\xBD[31mb");  // no terminal escapes
  TetComplex c = test::sphere3(1);
  c.provenance = "evil \xFE\xFF\x1b";
  const TetComplex back = through_file(c, "utf8");
  EXPECT_EQ(back.provenance, "evil \xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");
}

}  // namespace
}  // namespace hs
