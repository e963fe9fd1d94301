// The topology timeline: lower links on both paths, Morse's bookkeeping, the merged timeline
// against closed forms (the 3-sphere, the paper's 3-torus), sections between events against
// slices at random offsets, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "common/lower_link.h"
#include "engine/critical.h"
#include "engine/engine.h"
#include "meshing/description.h"
#include "test_support.h"
#include "topology/timeline.h"

namespace hs {
namespace {

glm::dvec4 random_normal(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return {g(rng), g(rng), g(rng), g(rng)};
}

const TetComplex& model_file(const std::string& name, std::int64_t sites) { return test::described(name, sites); }

std::vector<std::string> merged_sections(const Timeline& tl) {
  std::vector<std::string> out;
  for (const auto& m : tl.merged) out.push_back(m.shape.describe());
  return out;
}

// The host's reading of link codes: counts of components below (a) and above (b), boundary
// arcs (m) and upper components off the boundary (b_free).
TEST(LowerLink, CodesDecodeToBanchoffsIndices) {
  const auto code = [](unsigned a, unsigned b, unsigned m = 0, unsigned b_free = 0, bool boundary = false) {
    return a | (b << 8) | (m << 16) | (b_free << 24) | (boundary ? HS_LINK_BOUNDARY : 0u);
  };
  EXPECT_FALSE(classify_link(code(1, 1), 0, 0.0f));  // two discs: regular
  struct {
    std::uint32_t code;
    int index, multiplicity, euler_change;
  } cases[] = {
      {code(0, 1), 0, 1, 2},    // nothing below: a minimum, a sphere is born
      {code(1, 0), 3, 1, -2},   // nothing above: a maximum
      {code(2, 1), 1, 1, -2},   // two discs below: a saddle of index 1
      {code(1, 2), 2, 1, 2},    // an annulus below
      {code(3, 1), 1, 2, -4},   // a monkey saddle counts twice
      {code(2, 2), -1, 2, 0},   // index 1 and 2 at once: degenerate, Euler unchanged
      // On the boundary (h restricted to the boundary surface gives the index):
      {code(0, 1, 0, 0, true), 0, 1, 1},   // nothing below: a disc is born
      {code(1, 0, 0, 0, true), 2, 1, -1},  // everything below: a disc dies
      {code(1, 1, 0, 0, true), 0, 1, -1},  // a boundary minimum, the inside below: a hole opens
      {code(1, 1, 0, 1, true), 2, 1, 1},   // a boundary maximum, the inside above: a hole closes
      {code(1, 2, 4, 0, true), 1, 1, 1},   // two arcs below on the circle, joined inside: a band is cut
      {code(2, 1, 4, 0, true), 1, 1, -1},  // two arcs below, apart: a band is attached
  };
  for (const auto& c : cases) {
    const auto p = classify_link(c.code, 7, 1.5f);
    ASSERT_TRUE(p) << std::hex << c.code;
    EXPECT_EQ(p->index, c.index) << std::hex << c.code;
    EXPECT_EQ(p->multiplicity, c.multiplicity) << std::hex << c.code;
    EXPECT_EQ(p->euler_change, c.euler_change) << std::hex << c.code;
    EXPECT_EQ(p->vertex, 7);
  }
  EXPECT_FALSE(classify_link(code(1, 1, 2, 0, true), 0, 0.0f));  // a half-disc: regular
  EXPECT_THROW(classify_link(HS_LINK_OVERFLOW, 0, 0.0f), std::logic_error);
}

// The 3-sphere is convex: whatever the level and the normal, one minimum and one maximum, near
// -1 and 1 (the vertices lie on the unit sphere, closer to the poles as the level grows), and
// one sphere between.
TEST(Timeline, TheThreeSphereHasOneMinimumAndOneMaximum) {
  std::mt19937_64 rng(test::seed());
  for (int level = 1; level <= 3; ++level) {
    auto e = make_engine(test::sphere3(level), {Backend::OpenCL});
    for (int k = 0; k < 4; ++k) {
      const glm::dvec4 n = k == 0 ? glm::dvec4(0, 0, 0, 1) : random_normal(rng);
      const Timeline tl = compute_timeline(*e, Hyperplane::make(n, 0.0));
      ASSERT_EQ(merged_sections(tl), (std::vector<std::string>{"empty", "sphere", "empty"})) << level;
      const float tolerance = 0.5f / float(1 << level);  // about the mesh size
      EXPECT_NEAR(tl.merged[1].lo, -1.0f, tolerance) << level;
      EXPECT_NEAR(tl.merged[1].hi, 1.0f, tolerance) << level;
      EXPECT_GE(tl.critical.front().offset, -1.0f - 1e-5f);
      EXPECT_EQ(tl.critical.front().index, 0);
      EXPECT_EQ(tl.critical.back().index, 3);
      EXPECT_TRUE(tl.disagreements.empty()) << tl.disagreements.front();
    }
  }
}

// The paper's 3-torus along w: the smooth height has eight critical points, at w = -7, -5, -3,
// -1, 1, 3, 5, 7 with indices 0, 1, 1, 2, 1, 2, 2, 3 (a perfect Morse function: 1, 3, 3, 1
// are T^3's Betti numbers), so the merged timeline is empty, sphere, torus, genus 2, two tori,
// genus 2, torus, sphere, empty, the changes within a few mesh sizes of those values.
TEST(Timeline, ThePapersThreeTorusFollowsItsSmoothMorseFunction) {
  for (const std::uint64_t s : {test::seed(), test::seed() + 1}) {
    auto e = make_engine(test::torus3(6500, s), {Backend::OpenCL});
    const Timeline tl = compute_timeline(*e, Hyperplane::make({0, 0, 0, 1}, 0.0));
    ASSERT_EQ(merged_sections(tl),
              (std::vector<std::string>{"empty", "sphere", "torus", "genus-2 surface", "2 x torus", "genus-2 surface",
                                        "torus", "sphere", "empty"}))
        << "seed " << s;
    const float smooth[] = {-7, -5, -3, -1, 1, 3, 5, 7};
    for (std::size_t k = 0; k + 1 < tl.merged.size(); ++k) {
      EXPECT_NEAR(tl.events[tl.merged[k].first_event].offset, smooth[k], 0.3f) << k;
      EXPECT_NEAR(tl.events[tl.merged[k].last_event].offset, smooth[k], 0.3f) << k;
    }
    EXPECT_TRUE(tl.disagreements.empty());
    // The viewer's keys: from w = 0 (two tori) the next change leads into genus 2, the one
    // before into two tori again, then genus 2 below.
    const float up = tl.next_change(0.0f);
    ASSERT_LT(tl.merged_at(up), tl.merged.size());
    EXPECT_EQ(tl.merged[tl.merged_at(up)].shape.describe(), "genus-2 surface");
    EXPECT_EQ(tl.merged[tl.merged_at(tl.previous_change(up))].shape.describe(), "2 x torus");
    EXPECT_EQ(tl.merged[tl.merged_at(tl.previous_change(tl.previous_change(up)))].shape.describe(), "genus-2 surface");
    EXPECT_EQ(tl.next_change(100.0f), 100.0f);  // nothing above
  }
}

// Morse's bookkeeping on every example manifold and seeded random normals (closed, with
// boundary, non-orientable), and the section between events is what slicing at a random
// offset inside the interval gives.
TEST(Timeline, MorseBookkeepingHoldsAndIntervalsMatchSlices) {
  std::mt19937_64 rng(test::seed());
  const std::vector<std::pair<std::string, const TetComplex*>> complexes = {
      {"torus3", &test::torus3(6500)},
      {"sphere3", &test::sphere3(3)},
      {"klein3", &test::klein3(6500)},
      {"graph3", &model_file("graph3.toml", 3000)},
      {"thick_torus", &model_file("thick_torus.toml", 4000)},
  };
  for (const auto& [name, c] : complexes) {
    auto e = make_engine(*c, {Backend::OpenCL});
    for (int k = 0; k < 3; ++k) {
      const Hyperplane h = Hyperplane::make(random_normal(rng), 0.0);
      const Timeline tl = compute_timeline(*e, h);
      EXPECT_TRUE(tl.disagreements.empty()) << name << ": " << tl.disagreements.front();
      std::int64_t total = 0;
      for (const auto& ev : tl.events) total += ev.predicted_euler_change;
      EXPECT_EQ(total, 0) << name;  // empty below and above
      Surface s;
      for (std::size_t i = 1; i + 1 < tl.intervals.size(); ++i) {
        const TimelineInterval& in = tl.intervals[i];
        std::uniform_real_distribution<float> inside(in.lo, in.hi);
        float d = inside(rng);
        if (!(in.lo < d && d < in.hi)) d = in.probe;
        Hyperplane cut = h;
        cut.offset = d;
        e->slice(cut, s);
        const SectionShape shape = section_shape(s);
        EXPECT_TRUE(shape.same_as(in.shape)) << name << " at " << d << ": " << shape.describe() << " vs "
                                             << in.shape.describe();
      }
    }
  }
}

// Both paths find the same critical vertices at the same heights, to the bit, also when the
// OpenCL path's scratch is too small for most links (they are then finished on the host).
TEST(Timeline, CriticalPointsAgreeOnBothPaths) {
  std::mt19937_64 rng(test::seed() + 7);
  for (const TetComplex* c : {&test::torus3(6500), &test::klein3(6500), &model_file("thick_torus.toml", 4000)}) {
    const Hyperplane h = Hyperplane::make(random_normal(rng), 0.0);
    auto serial = make_engine(*c, {Backend::Serial});
    const std::vector<CriticalPoint> ref = find_critical_points(*serial, h);
    ASSERT_GE(ref.size(), 2u);
    for (const int capacity : {HS_LINK_CAPACITY, 4}) {
      EngineOptions o{Backend::OpenCL};
      o.link_capacity = capacity;
      auto opencl = make_engine(*c, o);
      const std::vector<CriticalPoint> got = find_critical_points(*opencl, h);
      ASSERT_EQ(got.size(), ref.size()) << capacity;
      for (std::size_t k = 0; k < ref.size(); ++k) {
        EXPECT_EQ(got[k].vertex, ref[k].vertex);
        EXPECT_EQ(got[k].offset, ref[k].offset);
        EXPECT_EQ(got[k].index, ref[k].index);
        EXPECT_EQ(got[k].multiplicity, ref[k].multiplicity);
        EXPECT_EQ(got[k].euler_change, ref[k].euler_change);
      }
    }
  }
}

// Per-component topology on sections whose surfaces are known: two Klein bottles (klein3 at a
// low w), a torus (the thickened Clifford torus), discs and annuli with boundary.
TEST(Timeline, SectionShapesNameTheSurfaces) {
  auto e = make_engine(test::klein3(6500), {Backend::Serial});
  Surface s;
  e->slice(Hyperplane::make({0, 0, 0, 1}, 0.3), s);
  EXPECT_EQ(section_shape(s).describe(), "2 x Klein bottle");
  auto t = make_engine(model_file("thick_torus.toml", 4000), {Backend::Serial});
  // The thickened Clifford torus T^2 x [-1, 1] along its x axis: the section at x = 0 is
  // (y, z, w) with |y| <= 1 + k t, (z, w) on a circle of radius 1 - k t: annuli.
  t->slice(Hyperplane::make({1, 0, 0, 0}, 0.05), s);
  const SectionShape shape = section_shape(s);
  ASSERT_FALSE(shape.components.empty());
  for (const auto& c : shape.components) EXPECT_GT(c.boundary_curves, 0) << shape.describe();
}

TEST(Timeline, BadInput) {
  EXPECT_THROW(Hyperplane::make({0, 0, 0, 0}, 0.0), ArgumentError);
  EXPECT_THROW(Hyperplane::make({NAN, 0, 0, 1}, 0.0), ArgumentError);
  EXPECT_THROW(Hyperplane::make({INFINITY, 0, 0, 1}, 0.0), ArgumentError);
  TetComplex empty;
  empty.provenance = "empty";
  EXPECT_THROW(
      {
        auto e = make_engine(empty, {Backend::Serial});
        compute_timeline(*e, Hyperplane::make({0, 0, 0, 1}, 0.0));
      },
      std::invalid_argument);
}

using test::dir;
using test::run;

TEST(Cli, TimelineTableJsonAndPicture) {
  const std::string file = dir() + "/tl.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 2 -q -o " + file).rc, 0);
  auto r = run("timeline " + file + " --normal 1,2,3,4");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("sphere"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Morse's bookkeeping holds"), std::string::npos) << r.out;
  for (const char* backend : {"serial", "opencl", "auto"}) {
    r = run("timeline " + file + " --json --backend " + std::string(backend));
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    if (std::string(backend) != "auto") {
      EXPECT_EQ(j["backend"], backend);
    }
    // The device is the backend's: the sequential path's is the host.
    EXPECT_EQ(j["device"].get<std::string>() == "host (one thread)", j["backend"] == "serial") << j["device"];
    ASSERT_EQ(j["critical"].size(), 2u);
    EXPECT_EQ(j["critical"][0]["index"], 0);
    EXPECT_EQ(j["critical"][1]["index"], 3);
    ASSERT_EQ(j["timeline"].size(), 3u);
    EXPECT_EQ(j["timeline"][1]["section"], "sphere");
    EXPECT_TRUE(j["timeline"][0]["lo"].is_null());  // -inf
    EXPECT_EQ(j["bookkeeping"]["holds"], true);
  }
  if (HS_WITH_GRAPHICS) {
    for (const char* ext : {".png", ".svg"}) {
      const std::string out = dir() + "/timeline" + ext;
      std::filesystem::remove(out);
      r = run("timeline " + file + " -o " + out);
      ASSERT_EQ(r.rc, 0) << r.err;
      ASSERT_TRUE(std::filesystem::exists(out)) << out;
      const std::string bytes = test::slurp(out);
      if (std::string(ext) == ".png") EXPECT_EQ(bytes.substr(1, 3), "PNG");
      else EXPECT_NE(bytes.find("<svg"), std::string::npos);
    }
  }
}

TEST(Cli, TimelineBadInput) {
  const std::string file = dir() + "/tl_bad.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  struct {
    std::string args, says;
  } cases[] = {
      {file + " --normal 0,0,0,0", "must not be zero"},
      {file + " --normal nan,0,0,1", "--normal"},
      {file + " --min-persistence 2", "--min-persistence"},
      {file + " -o " + dir() + "/t.jpg", HS_WITH_GRAPHICS ? ".png or .svg" : "no graphics"},
      {dir() + "/no_such.hsc", "no_such.hsc"},
      {"", "FILE is required"},
  };
  for (const auto& c : cases) {
    const auto r = run("timeline " + c.args);
    EXPECT_NE(r.rc, 0) << c.args;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
}

}  // namespace
}  // namespace hs
