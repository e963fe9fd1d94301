// The command-line program end to end: mesh, info, validate, slice, bench, --help, bad input
// (the graphics commands: test_cli_graphics.cpp).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "benchsuite/spec.h"
#include "cli_support.h"
#include "test_support.h"
#include "web/share_page.h"

namespace {

using namespace hs::test;
namespace fs = std::filesystem;

TEST(Cli, MeshThenInfoJsonReportsAClosedOrientableManifold) {
  const std::string file = dir() + "/t.hsc", vtu = dir() + "/t.vtu";
  Result r = run("mesh --sites 600 --seed 3 -o " + file + " --vtu " + vtu);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("[mesh] delaunay"), std::string::npos);  // progress on stderr
  EXPECT_NE(r.out.find("Euler characteristic 0"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(vtu));
  r = run("info " + file + " --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"vertices", "edges", "facets", "tets", "euler", "closed", "orientable", "manifold",
                        "boundary_facets", "edge_degree", "bytes_per_tet"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["euler"], 0);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["orientable"], true);
  EXPECT_EQ(j["manifold"], true);
  EXPECT_EQ(j["boundary_facets"], 0);
  EXPECT_EQ(j["vertices"].get<long>() - j["edges"].get<long>() + j["facets"].get<long>() - j["tets"].get<long>(), 0);
  EXPECT_LE(j["edge_degree"]["min"].get<int>(), j["edge_degree"]["max"].get<int>());
  EXPECT_LE(j["bytes_per_tet"].get<double>(), 72.0);
  r = run("validate " + file);
  EXPECT_EQ(r.rc, 0) << r.err;
}

// Either library triangulates the seams; for sites in general position both give the same
// complex, and the provenance names the one that is not the default.
// One schema for every command's JSON (docs/schema.json): each command's objects, each line of
// a sweep's, validated by the jsonschema package (Debian: python3-jsonschema).
TEST(Cli, EveryCommandsJsonFollowsTheSchema) {
  const std::string python = "/usr/bin/python3";
  if (run(python + " -c 'import jsonschema'", false).rc != 0) GTEST_SKIP() << "no jsonschema (Debian: python3-jsonschema)";
  const std::string d = dir() + "/schema";
  std::filesystem::create_directories(d);
  ASSERT_EQ(run("mesh --sites 800 -q -o " + d + "/t.hsc").rc, 0);
  ASSERT_EQ(run("mesh --model graph3 --sites 800 -q -o " + d + "/g.hsc").rc, 0);
  std::string all;
  for (const std::string& c : std::vector<std::string>{
           "mesh --sites 800 -q -o " + d + "/m.hsc --json", "info " + d + "/t.hsc --json", "validate " + d + "/t.hsc --json",
        "slice " + d + "/t.hsc --sweep 1:3:3 --normal 1,0,0,2 --json --stages", "selfcheck " + d + "/t.hsc --json",
        "slice " + d + "/t.hsc --offset 0.5 --crossings --json", "timeline " + d + "/t.hsc --json",
        "timeline " + d + "/g.hsc --json", "models --json", "upgrade " + d + "/t.hsc -o " + d + "/u.hsc --json",
        hs::have_page_slicer() ? "share " + d + "/t.hsc -o " + d + "/t.html --json" : "models --json"}) {
    const Result r = run(c);
    ASSERT_EQ(r.rc, 0) << c << ": " << r.err;
    ASSERT_FALSE(r.out.empty()) << c;
    all += r.out;
  }
  std::ofstream(d + "/all.jsonl") << all;
  const std::string check =
      "import json, sys, jsonschema\n"
      "schema = json.load(open(sys.argv[1]))\n"
      "jsonschema.Draft7Validator.check_schema(schema)\n"
      "v = jsonschema.Draft7Validator(schema)\n"
      "n = 0\n"
      "for line in open(sys.argv[2]):\n"
      "    for e in v.iter_errors(json.loads(line)):\n"
      "        print(line[:80], '|', e.message); n += 1\n"
      "sys.exit(1 if n else 0)\n";
  std::ofstream(d + "/check.py") << check;
  const Result r = run(python + " " + d + "/check.py " + HS_SOURCE_DIR + "/docs/schema.json " + d + "/all.jsonl", false);
  EXPECT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_GE(lines(all), 12);
}

// meshio, as much of the Python world reads meshes, reads the .vtu the commands write (one
// writer for mesh --vtu and import --vtu), with w alone as a point array, and the PLY and OBJ
// sections, crossing curves included.
TEST(Cli, MeshioReadsTheVtuPlyAndObjFiles) {
  const std::string python = "/usr/bin/python3";
  if (run(python + " -c 'import meshio'", false).rc != 0) GTEST_SKIP() << "no meshio (Debian: python3-meshio)";
  const std::string d = dir();
  ASSERT_EQ(run("mesh --sites 1000 -q -o " + d + "/mio.hsc --vtu " + d + "/mio.vtu").rc, 0);
  const std::string script =
      "import meshio, sys\n"
      "for path in sys.argv[1:]:\n"
      "    m = meshio.read(path)\n"
      "    tets = sum(len(c.data) for c in m.cells if c.type == 'tetra')\n"
      "    print(path.split('/')[-1], len(m.points), tets, ' '.join(sorted(m.point_data)))\n";
  std::ofstream(d + "/read.py") << script;
  const Result r = run(python + " " + d + "/read.py " + d + "/mio.vtu", false);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto info = nlohmann::json::parse(run("info " + d + "/mio.hsc --json").out);
  std::istringstream line(r.out);
  std::string name, arrays;
  long points = 0, tets = 0;
  line >> name >> points >> tets;
  std::getline(line, arrays);
  EXPECT_EQ(points, info["vertices"].get<long>());
  EXPECT_EQ(tets, info["tets"].get<long>());
  for (const char* a : {"R4", "normal4", "param", "w"}) EXPECT_NE(arrays.find(a), std::string::npos) << a << ":" << arrays;
  // Sections with their crossing curves: the PLY's surface alone (the curves beside it, in a PLY
  // of vertices and edges, which meshio's PLY reader does not take), the OBJ's curve points each
  // with a vn and a vt.
  ASSERT_EQ(run("mesh --model " + std::string(HS_SOURCE_DIR) + "/mesh/models/figure8_torus3.toml --sites 1500 -q -o " + d + "/f8.hsc").rc, 0);
  const Result x = run("slice " + d + "/f8.hsc --offset 0.1 --crossings --json -o " + d + "/x.ply");
  ASSERT_EQ(x.rc, 0) << x.err;
  const auto j = nlohmann::json::parse(x.out);
  ASSERT_GT(j["self_intersection"]["segments"].get<long>(), 0) << x.out;
  ASSERT_EQ(run("slice " + d + "/f8.hsc --offset 0.1 --crossings -o " + d + "/x.obj").rc, 0);
  const std::string curves = slurp(d + "/x_crossings.ply");
  EXPECT_NE(curves.find("element edge " + std::to_string(j["self_intersection"]["segments"].get<long>()) + "\n"),
            std::string::npos);
  EXPECT_EQ(slurp(d + "/x.ply").find("element edge"), std::string::npos);
  const std::string both =
      "import meshio, sys\n"
      "for path in sys.argv[1:]:\n"
      "    m = meshio.read(path)\n"
      "    print(len(m.points), sum(len(c.data) for c in m.cells if c.type == 'triangle'))\n";
  std::ofstream(d + "/read2.py") << both;
  const Result r2 = run(python + " " + d + "/read2.py " + d + "/x.ply " + d + "/x.obj", false);
  ASSERT_EQ(r2.rc, 0) << r2.err;
  std::istringstream counts(r2.out);
  long ply_points = 0, ply_triangles = 0, obj_points = 0, obj_triangles = 0;
  counts >> ply_points >> ply_triangles >> obj_points >> obj_triangles;
  EXPECT_EQ(ply_points, j["vertices"].get<long>());
  EXPECT_EQ(ply_triangles, j["triangles"].get<long>());
  EXPECT_EQ(obj_triangles, j["triangles"].get<long>());
  EXPECT_GT(obj_points, ply_points);  // the curve points follow the surface's
}

TEST(Cli, MeshWithEitherTriangulator) {
  std::string body[2];
  int k = 0;
  for (const char* with : {"cgal", "tetgen"}) {
    const std::string file = dir() + "/tri_" + with + ".hsc";
    Result r = run(std::string("mesh --sites 1500 --relax 1 --slivers 1 -q --json --triangulator ") + with + " -o " + file);
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["provenance"].get<std::string>().find("triangulator=tetgen") != std::string::npos,
              std::string(with) == "tetgen")
        << j["provenance"];
    r = run("slice " + file + " --offset 2.9 -o " + dir() + "/tri_" + with + ".obj");
    ASSERT_EQ(r.rc, 0) << r.err;
    const std::string obj = slurp(dir() + "/tri_" + with + ".obj");
    const std::size_t provenance = obj.find("# complex ");
    ASSERT_NE(provenance, std::string::npos);
    body[k++] = obj.substr(obj.find('\n', provenance));  // all but the header's provenance line
  }
  EXPECT_FALSE(body[0].empty());
  EXPECT_EQ(body[0], body[1]);
  const Result bad = run("mesh --sites 1500 -q --triangulator qhull -o " + dir() + "/tri_bad.hsc");
  EXPECT_NE(bad.rc, 0);
  EXPECT_NE(bad.err.find("--triangulator"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir() + "/tri_bad.hsc"));
}

TEST(Cli, Sphere3AndMeshJson) {
  const std::string file = dir() + "/s.hsc";
  Result r = run("mesh --model sphere3 --level 2 -q --json -o " + file);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["tets"], 16 * 64);
  EXPECT_EQ(j["euler"], 0);
  EXPECT_TRUE(j.contains("stages"));
}

// `models` lists the built-in models and the shipped descriptions; each description meshes
// into a valid complex through `mesh --model FILE.toml`, and a bad --param is one line.
TEST(Cli, ModelsListsTheExamplesAndEachMeshes) {
  Result r = run("models --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["builtin"].size(), 4u);
  ASSERT_GE(j["files"].size(), 3u);
  for (const auto& f : j["files"]) {
    const std::string file = f["file"].get<std::string>();
    EXPECT_EQ(f["name"].get<std::string>().find("does not load"), std::string::npos) << file;
    r = run("mesh --model " + file + " --sites 2000 -q -o " + dir() + "/m.hsc");
    ASSERT_EQ(r.rc, 0) << file << ": " << r.err;
    EXPECT_EQ(run("validate " + dir() + "/m.hsc").rc, 0) << file;
  }
  r = run("mesh --model " + std::string(HS_SOURCE_DIR) + "/mesh/models/torus3.toml --param a=2.5 -q -o " + dir() + "/x.hsc");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("the 2-tori would cross the alpha-axis"), std::string::npos) << r.err;
}

TEST(Cli, EveryCommandHasHelpAndVersion) {
  for (const char* c : {"", "mesh ", "import ", "gmsh-part ", "models ", "info ", "validate ", "slice ", "timeline ",
                        "render ", "demo ", "bench ", "view "}) {
    Result r = run(std::string(c) + "--help");
    EXPECT_EQ(r.rc, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c << r.out;
    r = run(std::string(c) + "--version");
    EXPECT_EQ(r.rc, 0) << c;
    EXPECT_EQ(r.out, "hyperslice 0.1\n") << c;
  }
  // An unknown command is named, with the known ones, as a usage error.
  const Result r = run("frobnicate x.hsc");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("timeline"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1);
}

// The meshing methods from the command line: the JSON names the method and its figures; the
// method before the seams is the same file as the paper's way asked for by name; options that
// need the seams are refused with the constrained faces, in one line, before any work.
TEST(Cli, MeshMethodsAreNamedAndTheirOptionsChecked) {
  const std::string a = dir() + "/seams.hsc", b = dir() + "/constrained.hsc";
  Result r = run("mesh --sites 1500 --seed 2 --json -q -o " + a);
  ASSERT_EQ(r.rc, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["seams"], "delaunay");
  EXPECT_EQ(j["relaxed"], 4);
  EXPECT_GT(j["seam_copies"].get<double>(), 0.0);
  EXPECT_GT(j["chord_error"].get<double>(), 0.0);
  EXPECT_EQ(j["metric_scale"].size(), 3u);
  r = run("mesh --sites 1500 --seed 2 --density paper --seams constrained --json -q -o " + b);
  ASSERT_EQ(r.rc, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["seams"], "constrained");
  EXPECT_FALSE(j.contains("seam_copies"));
  EXPECT_GT(j["quality"]["share_dihedral_below_10"].get<double>(),
            nlohmann::json::parse(run("info --json " + a).out)["quality"]["share_dihedral_below_10"].get<double>());
  for (const std::string bad : {"--seams constrained --relax 2", "--seams constrained --slivers 1", "--density fine",
                                "--seams glued", "--relax 101", "--slivers -2"}) {
    r = run("mesh --sites 1500 " + bad + " -q -o " + dir() + "/bad.hsc");
    EXPECT_NE(r.rc, 0) << bad;
    EXPECT_EQ(lines(r.err), 1) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir() + "/bad.hsc")) << bad;
  }
}

TEST(Cli, BadInputGetsOneClearLineAndNoFile) {
  const std::string file = dir() + "/never.hsc";
  fs::remove(file);
  Result r = run("mesh --param a=3 --param b=2 -o " + file);
  EXPECT_NE(r.rc, 0);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("a - 1 must exceed b"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file));

  r = run("mesh --param a=four -o " + file);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("not a number"), std::string::npos) << r.err;
  r = run("mesh --model klein -o " + file);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("unknown model"), std::string::npos) << r.err;
  r = run("mesh --model sphere3 --level 9 -q -o " + file);
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("--level"), std::string::npos) << r.err;
  r = run("mesh --sites 600 -q -o " + dir() + "/no/such/dir/x.hsc");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("no/such/dir/x.hsc"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file));

  r = run("info " + dir() + "/missing.hsc");
  EXPECT_NE(r.rc, 0);
  EXPECT_EQ(lines(r.err), 1);
  EXPECT_NE(r.err.find("missing.hsc"), std::string::npos) << r.err;

  std::ofstream(dir() + "/garbage.hsc") << "not a complex at all, just some words in a file, long enough to hold a header";
  r = run("validate " + dir() + "/garbage.hsc");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("magic"), std::string::npos) << r.err;

  r = run("mesh --sites 40 -q -o " + file);
  EXPECT_NE(r.rc, 0);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("too few for this box"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file));

  r = run("frobnicate");
  EXPECT_NE(r.rc, 0);
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST(Cli, SliceJsonReportsTheSectionOnBothBackends) {
  const std::string file = dir() + "/s.hsc", ply = dir() + "/s.ply";
  ASSERT_EQ(run("mesh --model sphere3 --level 3 -q -o " + file).rc, 0);
  for (const char* backend : {"serial", "opencl"}) {
    Result r = run("slice " + file + " --offset 0.3 --normal 1,1,1,1 --json --repeat 3 --backend " + backend + " -o " + ply);
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* k : {"offset", "tets", "active_tets", "triangles", "vertices", "euler", "components",
                          "watertight", "oriented", "backend", "device", "ms"})
      EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["euler"], 2);
    EXPECT_EQ(j["components"], 1);
    EXPECT_EQ(j["watertight"], true);
    EXPECT_EQ(j["oriented"], true);
    EXPECT_EQ(j["backend"], backend);
    EXPECT_GT(j["ms"].get<double>(), 0.0);
    EXPECT_TRUE(fs::exists(ply));
  }
  // The default, auto: this small complex's sections run on the sequential path, and say so.
  Result a = run("slice " + file + " --offset 0.3 --json");
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_EQ(nlohmann::json::parse(a.out)["backend"], "serial");
  Result r = run("slice " + file + " --sweep -0.5:0.5:3 --json -o " + dir() + "/sweep.vtp");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(lines(r.out), 3);
  for (const char* f : {"/sweep_0000.vtp", "/sweep_0001.vtp", "/sweep_0002.vtp"}) EXPECT_TRUE(fs::exists(dir() + f)) << f;
  // Beside a VTP sweep, a ParaView collection timed by offset, naming the files beside it.
  const std::string pvd = slurp(dir() + "/sweep.pvd");
  EXPECT_NE(pvd.find("type=\"Collection\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("timestep=\"-0.5\" group=\"\" part=\"0\" file=\"sweep_0000.vtp\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("timestep=\"0\" group=\"\" part=\"0\" file=\"sweep_0001.vtp\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("timestep=\"0.5\" group=\"\" part=\"0\" file=\"sweep_0002.vtp\""), std::string::npos) << pvd;
  // Each file carries its hyperplane (normal, basis, offset) and counts as field data.
  const std::string vtp = slurp(dir() + "/sweep_0001.vtp");
  for (const char* name : {"Name=\"e1\"", "Name=\"e3\"", "Name=\"unit_normal\"", "Name=\"offset\"", "Name=\"triangles\"",
                           "Name=\"euler\""})
    EXPECT_NE(vtp.find(name), std::string::npos) << name;
  // The hyperplane as numbers a ParaView Calculator can use: 4-tuples of Float64.
  for (const char* name : {"normal", "unit_normal", "e1", "e2", "e3"})
    EXPECT_NE(vtp.find("type=\"Float64\" Name=\"" + std::string(name) + "\" NumberOfComponents=\"4\""), std::string::npos)
        << name;
  EXPECT_NE(vtp.find("Name=\"unit_normal\" NumberOfComponents=\"4\" NumberOfTuples=\"1\" format=\"ascii\">0 0 0 1<"),
            std::string::npos);
  // The collection's times to the last bit, as the field data has the offsets (17 digits).
  ASSERT_EQ(run("slice " + file + " --sweep 0:1:4 -o " + dir() + "/third.vtp").rc, 0);
  EXPECT_NE(slurp(dir() + "/third.pvd").find("timestep=\"0.33333333333333331\""), std::string::npos)
      << slurp(dir() + "/third.pvd");
  EXPECT_NE(slurp(dir() + "/third_0001.vtp").find(">0.33333333333333331<"), std::string::npos);
  r = run("slice " + file + " --offset 3 --json");  // misses the sphere: empty, not an error
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["triangles"], 0);
}

// A version 1 file (the format before the engine's resident form) still slices; `upgrade`
// rewrites it in place as version 2, the same complex; a second upgrade has nothing to do; -o
// leaves the original as it was. `validate` says when a file was validated before, and
// --revalidate checks it again.
TEST(Cli, UpgradeRewritesVersionOneFilesAndValidationIsRemembered) {
  const std::string v1 = dir() + "/old.hsc", copy = dir() + "/new.hsc";
  {
    const std::vector<char> b = hs::test::version1_bytes(hs::test::torus3(600));
    std::ofstream(v1, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
  }
  const std::string before = slurp(v1);
  const Result s1 = run("slice " + v1 + " --offset 0.4 --json");
  ASSERT_EQ(s1.rc, 0) << s1.err;
  const Result o = run("upgrade " + v1 + " -o " + copy + " --json");
  ASSERT_EQ(o.rc, 0) << o.err;
  EXPECT_EQ(slurp(v1), before) << "-o must not touch the original";
  const nlohmann::json j = nlohmann::json::parse(o.out);
  EXPECT_EQ(j["version_read"], 1);
  EXPECT_EQ(j["version_written"], 2);
  const Result u = run("upgrade " + v1);
  ASSERT_EQ(u.rc, 0) << u.err;
  EXPECT_NE(u.out.find("version 1"), std::string::npos) << u.out;
  EXPECT_EQ(slurp(v1), slurp(copy));
  EXPECT_NE(run("upgrade " + v1).out.find("nothing to do"), std::string::npos);
  const nlohmann::json info = nlohmann::json::parse(run("info " + v1 + " --json").out);
  EXPECT_EQ(info["file_version"], 2);
  EXPECT_TRUE(info["valid"]);
  const Result s2 = run("slice " + v1 + " --offset 0.4 --json");
  ASSERT_EQ(s2.rc, 0) << s2.err;
  const nlohmann::json a = nlohmann::json::parse(s1.out), b = nlohmann::json::parse(s2.out);
  for (const char* k : {"triangles", "vertices", "euler", "components", "active_tets"}) EXPECT_EQ(a[k], b[k]) << k;
  // Validated once (by the commands above): remembered, and checked again on request.
  EXPECT_NE(run("validate " + v1).out.find("validated before"), std::string::npos);
  const Result again = run("validate " + v1 + " --revalidate");
  EXPECT_EQ(again.rc, 0);
  EXPECT_EQ(again.out.find("validated before"), std::string::npos) << again.out;
  for (const char* cmd : {"slice", "timeline", "info", "validate", "selfcheck", "export"})
    EXPECT_NE(run(std::string(cmd) + " --help").out.find("--revalidate"), std::string::npos) << cmd;
  const Result missing = run("upgrade " + dir() + "/none.hsc");
  EXPECT_EQ(missing.rc, 1);
  EXPECT_EQ(lines(missing.err), 1) << missing.err;
}

TEST(Cli, SliceBadInput) {
  const std::string file = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  struct { std::string args, says; } cases[] = {
      {"--normal 0,0,0,0", "must not be zero"},
      {"--normal 1,2,x,4", "is not a number"},
      {"--normal 1,2,3", "four numbers"},
      {"--sweep 1:2", "A:B:COUNT"},
      {"--sweep 1:2:0", "COUNT must be"},
      {"--sweep a:2:3", "must be numbers"},
      {"--backend cuda", "--backend"},
      {"-o " + dir() + "/x.stl", ".ply, .obj or .vtp"},
      {"-o " + dir() + "/no/such/x.ply", "no/such/x.ply"},
  };
  for (const auto& c : cases) {
    const Result r = run("slice " + file + " " + c.args);
    EXPECT_NE(r.rc, 0) << c.args;
    EXPECT_EQ(lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir() + "/no/such/x.ply"));
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[bytes.size() / 2] ^= 1;
  std::ofstream(dir() + "/damaged.hsc", std::ios::binary) << bytes;
  const Result r = run("slice " + dir() + "/damaged.hsc");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("digest"), std::string::npos) << r.err;
}

TEST(Cli, NoOpenClPlatformIsOneClearLine) {
  const std::string file = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  const std::string empty = dir() + "/no-icd";
  fs::create_directories(empty);
  const std::string env = "OCL_ICD_VENDORS=" + empty + " OPENCL_VENDOR_PATH=" + empty + " " + std::string(HS_BINARY);
  const int status = std::system((env + " slice " + file + " --backend opencl 2>" + dir() + "/err >/dev/null").c_str());
  EXPECT_NE(WEXITSTATUS(status), 0);
  const std::string err = slurp(dir() + "/err");
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find("--backend serial"), std::string::npos) << err;
  // The default (auto) slices on the sequential path (a one-off slice never starts OpenCL);
  // where it would start the OpenCL path (the timeline's vertex links), it says so and goes on.
  const int ok = std::system((env + " slice " + file + " --json >" + dir() + "/out 2>" + dir() + "/note").c_str());
  EXPECT_EQ(WEXITSTATUS(ok), 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir() + "/out"))["backend"], "serial");
  const int tl = std::system((env + " timeline " + file + " --json >" + dir() + "/out 2>" + dir() + "/note").c_str());
  EXPECT_EQ(WEXITSTATUS(tl), 0);
  std::string note, line;
  std::istringstream all(slurp(dir() + "/note"));
  while (std::getline(all, line))
    if (line.find("[timeline]") == std::string::npos) note += line + "\n";
  EXPECT_EQ(lines(note), 1) << note;
  EXPECT_NE(note.find("runs on the sequential path"), std::string::npos) << note;
}

// --backend auto falls back to the sequential path only when there is no device at all: a
// device that was asked for and does not exist is an error, whatever the backend.
TEST(Cli, AMissingDeviceIsAnErrorUnderEveryBackend) {
  const std::string file = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  for (const std::string backend : {"", " --backend auto", " --backend opencl"}) {
    const Result r = run("slice " + file + " --device 9" + backend + " --json");
    EXPECT_EQ(r.rc, 1) << backend << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--device 9: there are only"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_EQ(run("slice " + file + " --device 0 --json").rc, 0);
}

// A kernel program that does not build (broken here through HS_CL_BUILD_OPTIONS: -Werror makes
// a redefined macro an error) stops the command with one line naming the build log's first
// error, under the default --backend auto (where it starts its OpenCL path: the timeline's
// vertex links) as under opencl: it is not taken for a missing device.
TEST(Cli, ABrokenKernelIsAnErrorUnderEveryBackend) {
  const std::string file = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  for (const std::string command : {"timeline", "timeline --backend auto", "slice --backend opencl"}) {
    const std::string verb = command.substr(0, command.find(' ')), backend = command.substr(verb.size());
    const Result r = run(verb + " " + file + backend + " --json", true, "HS_CL_BUILD_OPTIONS='-Werror -DHS_SCAN_BLOCK=0' ");
    EXPECT_EQ(r.rc, 1) << backend << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("OpenCL build of kernels/slice.cl failed"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // The sequential path builds nothing.
  EXPECT_EQ(run("slice " + file + " --backend serial --json", true, "HS_CL_BUILD_OPTIONS='-Werror -DHS_SCAN_BLOCK=0' ").rc,
            0);
}

// `bench --quick` runs, and its records are complete and consistent (no timing is checked):
// the main run's serial and OpenCL records for every plane, then the thread-scaling children's
// OpenCL records, one per plane with 1 thread and one per plane with 2.
TEST(Cli, BenchQuickRecordsAreCompleteAndConsistent) {
  const Result r = run("bench --quick --json --repeat 2 --cache " + dir() + "/cache");
  ASSERT_EQ(r.rc, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::map<std::string, nlohmann::json> main_run;
  std::map<int, std::set<std::string>> child_planes;  // threads -> planes
  int records = 0;
  std::map<std::string, std::map<std::string, nlohmann::json>> isosurfaces;  // isovalue -> backend -> record
  std::map<std::string, nlohmann::json> torus_vtk;                             // plane -> VTK's record
  std::map<std::string, nlohmann::json> torus_vtk_tree;                        // plane -> VTK's with its scalar tree
  std::set<std::string> sweeps;                                                // backends of the sweep figures
  std::vector<std::size_t> latency_bytes;                                      // the latency probe's sizes
  std::set<std::string> commands;                                               // the user's figures
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j.value("mesh", "") == "box") {
      isosurfaces[j["plane"].get<std::string>()][j["backend"].get<std::string>()] = j;
      continue;
    }
    if (j.value("record", "") == "sweep") {
      sweeps.insert(j["backend"].get<std::string>());
      EXPECT_EQ(j["slices"], 100);
      EXPECT_GT(j["sweep_ms"].get<double>(), 0.0);
      EXPECT_GT(j["independent_ms"].get<double>(), 0.0);
      EXPECT_NEAR(j["ratio"].get<double>(), j["independent_ms"].get<double>() / j["sweep_ms"].get<double>(), 1e-9);
      // Every cut tetrahedron is counted once among the distinct ones and once per offset
      // that cuts it among the pairs; the paper-size torus is cut all over between -7 and 7.
      EXPECT_GT(j["distinct_cut_tets"].get<long>(), j["tets"].get<long>() / 2) << line;
      EXPECT_LE(j["distinct_cut_tets"].get<long>(), j["tets"].get<long>()) << line;
      EXPECT_GE(j["pairs"].get<long>(), j["distinct_cut_tets"].get<long>()) << line;
      continue;
    }
    if (j.value("record", "") == "target" || j.value("record", "") == "command_target") {
      ADD_FAILURE() << "a --quick run has no 800,000-site records to hold to the targets: " << line;
      continue;
    }
    if (j.value("record", "") == "command") {
      // The user's figures: whole commands in fresh processes, on the paper-size file.
      commands.insert(j.at("command").get<std::string>());
      EXPECT_EQ(j.at("sites"), 6500) << line;
      EXPECT_EQ(j.at("wall_s").size(), 3u) << line;
      EXPECT_GT(j.at("median_s").get<double>(), 0.0) << line;
      EXPECT_GT(j.at("peak_mib").get<double>(), 1.0) << line;
      EXPECT_GT(j.at("file_mib").get<double>(), 0.5) << line;
      continue;
    }
    if (j.value("record", "") == "latency") {
      latency_bytes.push_back(j.at("bytes").get<std::size_t>());
      EXPECT_GT(j.at("ns_per_load").get<double>(), 0.0) << line;
      continue;
    }
    if (j["backend"] == "vtk") {
      EXPECT_TRUE(torus_vtk.emplace(j["plane"].get<std::string>(), j).second) << "twice: " << line;
      continue;
    }
    if (j["backend"] == "vtk-tree") {
      EXPECT_EQ(j["plane"], "w=6.6") << line;  // the small section, what the tree is for
      EXPECT_GT(j["index_build_ms"].get<double>(), 0.0) << line;
      EXPECT_TRUE(torus_vtk_tree.emplace(j["plane"].get<std::string>(), j).second) << "twice: " << line;
      continue;
    }
    for (const char* k : {"sites", "tets", "plane", "active_tets", "triangles", "backend", "device", "threads", "ms",
                          "ms_min", "ms_max", "mtets_per_s", "triangles_per_s", "bytes_per_tet", "bandwidth_gb_s",
                          "floor_ms", "ratio_to_floor", "read_bytes", "read_floor_ms", "ratio_to_read_floor",
                          "peak_mib", "stages_ms"})
      ASSERT_TRUE(j.contains(k)) << k << " in " << line;
    EXPECT_LE(j["ms_min"].get<double>(), j["ms"].get<double>());
    EXPECT_LE(j["ms"].get<double>(), j["ms_max"].get<double>());
    EXPECT_GT(j["bandwidth_gb_s"].get<double>(), 0.0);
    EXPECT_LE(j["bytes_per_tet"].get<double>(), 72.0);
    // What a slice reads is a part of the resident complex (a small section a small part).
    const double resident = j["bytes_per_tet"].get<double>() * j["tets"].get<double>();
    EXPECT_GT(j["read_bytes"].get<double>(), 0.0);
    EXPECT_LT(j["read_bytes"].get<double>(), 1.5 * resident) << line;
    if (j["plane"] == "w=6.6") {
      EXPECT_LT(j["read_bytes"].get<double>(), 0.5 * resident) << line;
    }
    ++records;
    const std::string plane = j["plane"].get<std::string>(), backend = j["backend"].get<std::string>();
    // The main run's OpenCL records carry the ratio to its serial records; a child's do not.
    const bool child = backend == "opencl" && !j.contains("speedup_vs_serial");
    if (child) {
      EXPECT_TRUE(child_planes[j["threads"].get<int>()].insert(plane).second) << "twice: " << line;
    } else {
      EXPECT_TRUE(main_run.emplace(plane + "/" + backend, j).second) << "twice: " << line;
    }
  }
  EXPECT_EQ(records, 6 + 6);  // 3 planes x 2 backends, then 3 planes x {1, 2} threads
  EXPECT_EQ(sweeps, (std::set<std::string>{"opencl", "serial"}));
  EXPECT_EQ(latency_bytes, hs::bench::latency_working_sets(true));  // --quick's working sets, smallest first
  for (const char* c : {"slice -o out.vtp", "info", "validate", "validate --revalidate", "timeline"})
    EXPECT_TRUE(commands.count(c)) << c;
#if HS_WITH_VTK
  EXPECT_TRUE(commands.count("vtk read+contour+write"));
#endif
#if HS_WITH_VTK
  // VTK's contour filter on the torus's planes, beside both paths: the same triangle count.
  ASSERT_EQ(torus_vtk.size(), 3u) << r.out;
  for (const auto& [plane, v] : torus_vtk) {
    EXPECT_EQ(v["triangles"], main_run.at(plane + "/opencl")["triangles"]) << plane;
    EXPECT_TRUE(main_run.at(plane + "/opencl").contains("speedup_vs_vtk")) << plane;
  }
  // With its scalar tree VTK visits fewer cells and finds the same section.
  ASSERT_EQ(torus_vtk_tree.size(), 1u) << r.out;
  EXPECT_EQ(torus_vtk_tree.at("w=6.6")["triangles"], torus_vtk.at("w=6.6")["triangles"]);
  for (const char* b : {"/opencl", "/serial"})
    EXPECT_GT(main_run.at(std::string("w=6.6") + b).value("speedup_vs_vtk_tree", 0.0), 0.0) << b;
  // The isosurfaces of the imported box: both paths and VTK at each isovalue, with VTK's
  // triangle count equal to ours (the oracle, here in the benchmark too).
  ASSERT_EQ(isosurfaces.size(), 3u) << r.out;
  for (const auto& [iso, by_backend] : isosurfaces) {
    ASSERT_EQ(by_backend.size(), 3u) << iso;
    EXPECT_EQ(by_backend.at("opencl")["triangles"], by_backend.at("vtk")["triangles"]) << iso;
    EXPECT_EQ(by_backend.at("serial")["triangles"], by_backend.at("vtk")["triangles"]) << iso;
    EXPECT_GT(by_backend.at("opencl")["triangles"].get<int>(), 0) << iso;
    EXPECT_TRUE(by_backend.at("opencl").contains("speedup_vs_vtk")) << iso;
  }
#else
  EXPECT_TRUE(isosurfaces.empty());
  EXPECT_TRUE(torus_vtk.empty());
#endif
  const std::set<std::string> planes{"w=2.9", "w=6.6", "oblique"};
  ASSERT_EQ(child_planes.size(), 2u) << r.out;
  EXPECT_EQ(child_planes[1], planes);
  EXPECT_EQ(child_planes[2], planes);
  for (const std::string& plane : planes) {
    const auto& s = main_run.at(plane + "/serial");
    const auto& o = main_run.at(plane + "/opencl");
    EXPECT_EQ(s["threads"], 1);
    EXPECT_EQ(s["triangles"], o["triangles"]);
    EXPECT_TRUE(s["stages_ms"].contains("route"));
  }
}

#if !HS_WITH_GRAPHICS
// A build without graphics lists the graphics commands and answers each with one line.
TEST(Cli, GraphicsCommandsSayThisBuildHasNone) {
  for (const char* c : {"render x.hsc -o x.png", "demo", "view x.hsc"}) {
    const Result r = run(c);
    EXPECT_EQ(r.rc, 1) << c;
    EXPECT_EQ(lines(r.err), 1) << c << ": " << r.err;
    EXPECT_NE(r.err.find("this build has no graphics"), std::string::npos) << c << ": " << r.err;
  }
}
#endif

}  // namespace
