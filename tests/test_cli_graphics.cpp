// The graphics commands end to end: render, demo, view (built with HS_WITH_GRAPHICS).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "files/child_process.h"
#include "render/image.h"

namespace {

using namespace hs::test;
namespace fs = std::filesystem;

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

// A folder's name is only a name: quotes and shell syntax in it run nothing, and the video is
// still made there (ffmpeg runs from an argument vector, in the folder). The contact sheet
// holds at most 16 frames, whatever the sweep's length.
TEST(Cli, RenderSweepIntoHostileFolderNamesRunsNothing) {
  const std::string d = dir(), file = d + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  fs::remove(d + "/INJECTED");
  for (const std::string name : {"r';touch INJECTED;'", "Bob's sweep", "$(touch INJECTED)", "100%d frames"}) {
    const std::string folder = d + "/" + name;
    fs::remove_all(folder);
    const Result r = run("render '" + file + "' --sweep -0.5:0.5:20 --size 64x48 -q -o \"" +
                             std::regex_replace(folder, std::regex("([$`\"\\\\])"), "\\$1") + "/\"",
                         true, "cd '" + d + "' && ");
    ASSERT_EQ(r.rc, 0) << name << ": " << r.err;
    EXPECT_TRUE(fs::exists(folder + "/frame_0019.png")) << name;
    const hs::Image sheet = hs::read_png(folder + "/sheet.png");
    EXPECT_EQ(sheet.width, 4 * 32) << name;
    EXPECT_EQ(sheet.height, 4 * 24) << name;
    if (!hs::find_program("ffmpeg").empty()) {
      EXPECT_GT(fs::file_size(folder + "/sweep.mp4"), 0u) << name;
      EXPECT_GT(fs::file_size(folder + "/sweep.gif"), 0u) << name;
    }
    for (const auto& e : fs::directory_iterator(folder))
      EXPECT_NE(e.path().filename().string().rfind(".hs-", 0), 0u) << name << ": " << e.path();
  }
  EXPECT_FALSE(fs::exists(d + "/INJECTED"));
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

// Every shipped description meshes, and a section of each renders to a picture that shows
// something; the non-orientable one is viewed under Xvfb too.
TEST(Cli, EveryShippedExampleRendersAndTheKleinBottleViews) {
  Result r = run("models --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto models = nlohmann::json::parse(r.out)["files"];
  ASSERT_GE(models.size(), 4u);
  int k = 0;
  for (const auto& m : models) {
    const std::string file = m["file"].get<std::string>(), hsc = dir() + "/m" + std::to_string(k) + ".hsc",
                      png = dir() + "/m" + std::to_string(k) + ".png";
    ++k;
    ASSERT_EQ(run("mesh --model " + file + " --sites 2500 -q -o " + hsc).rc, 0) << file;
    ASSERT_EQ(run("info " + hsc).rc, 0) << file << " is not a valid complex";
    r = run("render " + hsc + " --offset 0.25 --size 160x120 -q -o " + png);
    ASSERT_EQ(r.rc, 0) << file << ": " << r.err;
    const hs::Image img = hs::read_png(png);
    int lit = 0;
    for (int y = 0; y < img.height - 20; ++y)
      for (int x = 0; x < img.width - 30; ++x) lit += img.at(x, y)[0] + img.at(x, y)[1] + img.at(x, y)[2] > 90;
    EXPECT_GT(lit, 50) << file << " shows nothing at w = 0.25";
    if (file.find("klein3") == std::string::npos) continue;
    ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0) << "xvfb-run is missing: run scripts/setup.sh";
    const std::string shot = dir() + "/klein-view.png";
    const std::string cmd = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(HS_BINARY) + " view " + hsc +
                            " --offset 0.5 --size 640x480 --frames 5 -q --screenshot " + shot + " 2>" + dir() + "/view-err";
    EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << slurp(dir() + "/view-err");
    EXPECT_EQ(hs::read_png(shot).width, 640);
  }
}

// render --crossings draws the self-intersection curves in white over the section, and the
// viewer shows them with --crossings.
TEST(Cli, RenderAndViewDrawTheCrossingCurves) {
  const std::string f8 = dir() + "/f8_render.hsc";
  ASSERT_EQ(run("mesh --model " + std::string(HS_SOURCE_DIR) + "/mesh/models/figure8_torus3.toml --sites 1500 -q -o " + f8).rc, 0);
  auto white = [&](const std::string& extra, const std::string& png) {
    const Result r = run("render " + f8 + " --offset 0.1 --size 320x240 --no-colour-bar -q " + extra + " -o " + png);
    EXPECT_EQ(r.rc, 0) << r.err;
    const hs::Image img = hs::read_png(png);
    int n = 0;
    for (int y = 0; y < img.height - 40; ++y)  // above the caption
      for (int x = 0; x < img.width; ++x) n += img.at(x, y)[0] > 230 && img.at(x, y)[1] > 230 && img.at(x, y)[2] > 230;
    return n;
  };
  const int plain = white("", dir() + "/f8_plain.png"), crossed = white("--crossings", dir() + "/f8_crossed.png");
  EXPECT_GT(crossed, plain + 40) << "the curves add white pixels (" << plain << " -> " << crossed << ")";
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0) << "xvfb-run is missing: run scripts/setup.sh";
  const std::string shot = dir() + "/f8-view.png";
  const std::string cmd = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(HS_BINARY) + " view " + f8 +
                          " --offset 0.1 --size 320x240 --frames 3 --crossings -q --screenshot " + shot + " 2>" +
                          dir() + "/f8-view-err";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << slurp(dir() + "/f8-view-err");
  EXPECT_EQ(hs::read_png(shot).width, 320);
}

// The render command's outputs follow mesh's and slice's rules: no missing folders made, a
// sweep wants a folder, and a failed sweep leaves no new folder.
TEST(Cli, RenderOutputsFollowTheSameRules) {
  const std::string file = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  Result r = run("render " + file + " -q -o " + dir() + "/missing/deeper/x.png");
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir() + "/missing"));
  r = run("render " + file + " --sweep 0:0.5:3 -q -o " + dir() + "/sw.png");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("give a folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() + "/sw.png"));
  r = run("render " + file + " --sweep 0:0.5:3 -q -o " + dir() + "/missing/deeper/");
  EXPECT_EQ(r.rc, 1);
  EXPECT_FALSE(fs::exists(dir() + "/missing"));
  // One level is made, as mkdir does.
  fs::remove_all(dir() + "/frames");
  r = run("render " + file + " --sweep 0:0.5:2 --size 64x48 -q -o " + dir() + "/frames/");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir() + "/frames/frame_0001.png"));
  // A bad camera is refused before the demo meshes anything.
  fs::remove_all(dir() + "/plates");
  r = run("demo --camera nan,0 -q -o " + dir() + "/plates");
  EXPECT_EQ(r.rc, 1);
  EXPECT_FALSE(fs::exists(dir() + "/plates"));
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
