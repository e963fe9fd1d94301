// The command-line program end to end: mesh, info, validate, --help, bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "render/image.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int rc;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  return {std::istreambuf_iterator<char>(f), {}};
}

// One folder per test, since ctest runs tests in parallel.
std::string dir() {
  const std::string d = std::string(HS_TEST_TMP) + "/cli-" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

Result run(const std::string& args) {
  const std::string out = dir() + "/stdout", err = dir() + "/stderr";
  const std::string cmd = std::string(HS_BINARY) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(Cli, MeshThenInfoJsonReportsAClosedOrientableManifold) {
  const std::string file = dir() + "/t.hsc", vtu = dir() + "/t.vtu";
  Result r = run("mesh --sites 600 --seed 3 -o " + file + " --vtu " + vtu);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("[mesh] tetgen"), std::string::npos);  // progress on stderr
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
  EXPECT_LE(j["bytes_per_tet"].get<double>(), 40.0);
  r = run("validate " + file);
  EXPECT_EQ(r.rc, 0) << r.err;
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

TEST(Cli, EveryCommandHasHelp) {
  for (const char* c : {"", "mesh ", "info ", "validate "}) {
    const Result r = run(std::string(c) + "--help");
    EXPECT_EQ(r.rc, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c << r.out;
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
  EXPECT_NE(r.err.find("too coarse"), std::string::npos) << r.err;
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
  Result r = run("slice " + file + " --sweep -0.5:0.5:3 --json -o " + dir() + "/sweep.vtp");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(lines(r.out), 3);
  for (const char* f : {"/sweep_0000.vtp", "/sweep_0001.vtp", "/sweep_0002.vtp"}) EXPECT_TRUE(fs::exists(dir() + f)) << f;
  r = run("slice " + file + " --offset 3 --json");  // misses the sphere: empty, not an error
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["triangles"], 0);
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
  EXPECT_NE(r.err.find("checksum"), std::string::npos) << r.err;
}

TEST(Cli, NoOpenClPlatformIsOneClearLine) {
  const std::string file = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  const std::string empty = dir() + "/no-icd";
  fs::create_directories(empty);
  const std::string cmd = "OCL_ICD_VENDORS=" + empty + " OPENCL_VENDOR_PATH=" + empty + " " + std::string(HS_BINARY) +
                          " slice " + file + " 2>" + dir() + "/err >/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_NE(WEXITSTATUS(status), 0);
  const std::string err = slurp(dir() + "/err");
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find("--backend serial"), std::string::npos) << err;
}

TEST(Cli, RenderOneSectionAndASweep) {
  const std::string file = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 2 -q -o " + file).rc, 0);
  Result r = run("render " + file + " --offset 0.3 --size 64x48 -q -o " + dir() + "/one.png");
  ASSERT_EQ(r.rc, 0) << r.err;
  const hs::Image img = hs::read_png(dir() + "/one.png");
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
  r = run("render " + file + " --sweep -0.5:0.5:3 --size 64x48 -o " + dir() + "/sweep/");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("[render] 3/3"), std::string::npos) << r.err;  // progress
  for (const char* f : {"frame_0000.png", "frame_0001.png", "frame_0002.png", "sheet.png"})
    EXPECT_TRUE(fs::exists(dir() + "/sweep/" + f)) << f;
  if (std::system("command -v ffmpeg >/dev/null") == 0) {  // the video is made where ffmpeg is installed
    EXPECT_GT(fs::file_size(dir() + "/sweep/sweep.mp4"), 0u);
    EXPECT_GT(fs::file_size(dir() + "/sweep/sweep.gif"), 0u);
  } else {
    EXPECT_NE(r.err.find("ffmpeg not installed"), std::string::npos) << r.err;
  }
  // An offset that misses the manifold: an empty picture with its caption, not an error.
  r = run("render " + file + " --offset 3 --size 160x120 -q -o " + dir() + "/empty.png");
  ASSERT_EQ(r.rc, 0) << r.err;
  const hs::Image empty = hs::read_png(dir() + "/empty.png");
  int bright = 0;
  for (int y = 0; y < empty.height; ++y)
    for (int x = 0; x < empty.width; ++x) bright += empty.at(x, y)[0] > 200;
  EXPECT_GT(bright, 50);  // the caption
}

TEST(Cli, RenderBadInput) {
  const std::string file = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  struct { std::string args, says; } cases[] = {
      {"--size 0x0 -o " + dir() + "/a.png", "--size"},
      {"--size 12 -o " + dir() + "/a.png", "WIDTHxHEIGHT"},
      {"-o /proc/hyperslice-nowhere/", "/proc/hyperslice-nowhere"},
      {"-o " + dir() + "/a.jpg", ".png"},
      {"--camera 1,2,x -o " + dir() + "/a.png", "--camera"},
      {"--camera 10 -o " + dir() + "/a.png", "AZ,EL[,DIST]"},
      {"--camera 10,20,-1 -o " + dir() + "/a.png", "distance must be positive"},
  };
  for (const auto& c : cases) {
    const Result r = run("render " + file + " " + c.args);
    EXPECT_NE(r.rc, 0) << c.args;
    EXPECT_EQ(lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir() + "/a.png"));
  const std::string cmd = "__EGL_VENDOR_LIBRARY_DIRS=" + dir() + "/no-egl " + std::string(HS_BINARY) + " render " + file +
                          " -q -o " + dir() + "/b.png 2>" + dir() + "/err >/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_NE(WEXITSTATUS(status), 0);
  const std::string err = slurp(dir() + "/err");
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find("EGL"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir() + "/b.png"));
}

// The main job end to end on a reduced mesh; its table agrees with `slice --json`.
TEST(Cli, DemoMakesThePlatesAndItsTableAgreesWithSlice) {
  const std::string out = dir() + "/plates";
  Result r = run("demo --sites 1500 --size 160x120 -q -o " + out);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("| 4 |"), std::string::npos) << r.out;
  for (int k = 1; k <= 8; ++k) EXPECT_TRUE(fs::exists(out + "/plate_" + std::to_string(k) + ".png")) << k;
  for (const char* f : {"plates.png", "plates.md", "plates.json", "torus3.hsc"}) EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  const auto table = nlohmann::json::parse(slurp(out + "/plates.json"));
  ASSERT_EQ(table["plates"].size(), 8u);
  EXPECT_EQ(table["paper"]["plate4_cut"], 7075);
  for (const auto& p : table["plates"]) {
    std::ostringstream offset;
    offset.precision(17);
    offset << p["offset"].get<double>();
    r = run("slice " + out + "/torus3.hsc --offset " + offset.str() + " --json");
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["active_tets"], p["active_tets"]);
    EXPECT_EQ(j["triangles"], p["triangles"]);
    EXPECT_EQ(j["euler"], p["euler"]);
    EXPECT_EQ(j["components"], p["components"]);
  }
}

// `bench --quick` runs, and its records are complete and consistent (no timing is checked).
TEST(Cli, BenchQuickRecordsAreCompleteAndConsistent) {
  const Result r = run("bench --quick --json --repeat 2 --cache " + dir() + "/cache");
  ASSERT_EQ(r.rc, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::map<std::string, nlohmann::json> by_key;
  int records = 0, scaling = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    for (const char* k : {"sites", "tets", "plane", "active_tets", "triangles", "backend", "device", "threads", "ms",
                          "ms_min", "ms_max", "mtets_per_s", "triangles_per_s", "bytes_per_tet", "bandwidth_gb_s",
                          "floor_ms", "ratio_to_floor", "peak_mib", "stages_ms"})
      ASSERT_TRUE(j.contains(k)) << k << " in " << line;
    EXPECT_LE(j["ms_min"].get<double>(), j["ms"].get<double>());
    EXPECT_LE(j["ms"].get<double>(), j["ms_max"].get<double>());
    EXPECT_GT(j["bandwidth_gb_s"].get<double>(), 0.0);
    EXPECT_LE(j["bytes_per_tet"].get<double>(), 40.0);
    ++records;
    if (j["threads"].get<int>() != 2 || j["backend"] != "opencl" || !j.contains("speedup_vs_serial")) {
      if (j["backend"] == "opencl") ++scaling;
    }
    by_key[j["plane"].get<std::string>() + "/" + j["backend"].get<std::string>()] = j;
  }
  EXPECT_GE(records, 6 + 6);  // 3 planes x 2 backends, then 3 planes x {1, 2} threads
  EXPECT_GE(scaling, 3);
  for (const char* plane : {"w=2.9", "w=6.6", "oblique"}) {
    const auto& s = by_key.at(std::string(plane) + "/serial");
    EXPECT_EQ(s["triangles"], by_key.at(std::string(plane) + "/opencl")["triangles"]);
    EXPECT_TRUE(s["stages_ms"].contains("route"));
  }
}

// The viewer under Xvfb: it starts, renders, takes a screenshot that shows the section, and
// exits; its script flags move the offset and the screenshot changes.
TEST(Cli, ViewerUnderXvfbShowsTheSectionAndFollowsTheOffset) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0) << "xvfb-run is missing: run scripts/setup.sh";
  const std::string file = dir() + "/t.hsc";
  ASSERT_EQ(run("mesh --sites 1500 -q -o " + file).rc, 0);
  auto shot = [&](const std::string& offset, const std::string& png) {
    const std::string cmd = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(HS_BINARY) + " view " + file +
                            " --offset " + offset + " --size 960x540 --frames 20 -q --screenshot " + png + " 2>" +
                            dir() + "/view-err";
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(WEXITSTATUS(status), 0) << slurp(dir() + "/view-err");
    return hs::read_png(png);
  };
  const hs::Image a = shot("1.0", dir() + "/a.png"), b = shot("6.0", dir() + "/b.png");
  ASSERT_EQ(a.width, 960);
  ASSERT_EQ(a.height, 540);
  // The section is drawn right of the panel (which is about 300 pixels wide): count lit pixels.
  auto lit = [](const hs::Image& img) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 320; x < img.width; ++x) n += img.at(x, y)[0] + img.at(x, y)[1] + img.at(x, y)[2] > 90;
    return n;
  };
  EXPECT_GT(lit(a), 500);
  EXPECT_GT(lit(b), 20);
  EXPECT_NE(a.rgba, b.rgba);
  EXPECT_GT(lit(a), 2 * lit(b));  // w = 1 cuts far more of the 3-torus than w = 6
}

TEST(Cli, ViewerWithoutADisplayPointsToRender) {
  const std::string file = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(HS_BINARY) + " view " + file + " 2>" +
                          dir() + "/err >/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_NE(WEXITSTATUS(status), 0);
  const std::string err = slurp(dir() + "/err");
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_NE(err.find("hyperslice render"), std::string::npos) << err;
}

}  // namespace
