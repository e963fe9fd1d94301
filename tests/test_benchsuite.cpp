// The benchmark suite as a library (benchsuite/): the spec, the record's JSON form, the
// bandwidth probe and the mesh cache (the whole suite runs in Cli.BenchQuick...).
#include <gtest/gtest.h>

#include <filesystem>

#include <glm/geometric.hpp>

#include "benchsuite/spec.h"
#include "benchsuite/suite.h"
#include "perf/timing.h"

namespace {

namespace fs = std::filesystem;
using namespace hs;

TEST(BenchSuite, SpecHasThePlatesAndAUnitObliqueNormal) {
  const auto planes = bench::planes();
  ASSERT_EQ(planes.size(), 3u);
  EXPECT_EQ(planes[0].name, "w=2.9");
  EXPECT_EQ(planes[1].name, "w=6.6");
  EXPECT_NEAR(glm::length(planes[2].normal), 1.0, 1e-12);
  EXPECT_EQ(bench::planes()[2].normal, planes[2].normal);  // seeded: the same every time
  EXPECT_EQ(bench::meshes(true).size(), 1u);
  EXPECT_EQ(bench::meshes(true)[0].sites, 6500);
  EXPECT_EQ(bench::meshes(false).back().sites, 800000);
}

TEST(BenchSuite, RecordJsonRoundTrips) {
  bench::Record r;
  r.sites = 6500;
  r.tets = 37175;
  r.vertices = 6000;
  r.active = 4073;
  r.triangles = 5000;
  r.plane = "w=2.9";
  r.backend = "opencl";
  r.device = "dev";
  r.threads = 2;
  r.median_ms = 0.5;
  r.min_ms = 0.4;
  r.max_ms = 0.9;
  r.bytes_per_tet = 36.5;
  r.bandwidth_gb_s = 50.0;
  r.floor_ms = 0.03;
  r.read_bytes = 2.5e5;
  r.read_floor_ms = 0.005;
  r.peak_mib = 100.0;
  r.ratio_to_serial = 1.5;
  r.stages = {{"classify", 0.1}, {"route", 0.2}};
  const nlohmann::ordered_json j = bench::to_json(r);
  EXPECT_EQ(j.begin().key(), "sites");  // insertion order: the columns of `bench --json`
  EXPECT_DOUBLE_EQ(j["mtets_per_s"].get<double>(), 37175 / (0.5 * 1e3));
  const bench::Record back = bench::record_from_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(back.plane, r.plane);
  EXPECT_EQ(back.threads, 2);
  EXPECT_EQ(back.triangles, r.triangles);
  EXPECT_DOUBLE_EQ(back.median_ms, r.median_ms);
  EXPECT_DOUBLE_EQ(back.ratio_to_serial, 1.5);
  EXPECT_DOUBLE_EQ(back.read_bytes, 2.5e5);
  EXPECT_DOUBLE_EQ(j["ratio_to_read_floor"].get<double>(), 0.5 / 0.005);
  ASSERT_EQ(back.stages.size(), 2u);
  EXPECT_EQ(back.stages[1].name, "route");
  nlohmann::json missing = nlohmann::json::parse(j.dump());
  missing.erase("threads");
  EXPECT_THROW(bench::record_from_json(missing), nlohmann::json::exception);
}

TEST(BenchSuite, BandwidthProbeMeasuresSomething) {
  const double one = bench::read_bandwidth(true, 1);
  EXPECT_GT(one, 1e8);   // more than 0.1 GB/s on any machine that runs this
  EXPECT_LT(one, 1e13);  // and less than 10 TB/s
}

// The latency probe's chain is one cycle through every line (else it would measure a smaller
// working set than it names), for sizes with and without a remainder of a power of two.
TEST(BenchSuite, LatencyProbeWalksOneCycleThroughEveryLine) {
  for (const std::uint32_t n : {1u, 2u, 3u, 64u, 1000u, 4096u}) {
    const std::vector<std::uint32_t> next = bench::random_cycle(n, 7);
    ASSERT_EQ(next.size(), n);
    std::vector<bool> seen(n, false);
    std::uint32_t at = 0, steps = 0;
    do {
      ASSERT_LT(next[at], n);
      ASSERT_FALSE(seen[at]) << "item " << at << " visited twice, n = " << n;
      seen[at] = true;
      at = next[at];
      ++steps;
    } while (at != 0 && steps <= n);
    EXPECT_EQ(steps, n) << "the cycle from 0 misses items, n = " << n;
  }
  EXPECT_NE(bench::random_cycle(1000, 1), bench::random_cycle(1000, 2));  // the seed matters
  EXPECT_GT(bench::load_latency_ns(4096, true), 0.0);
  EXPECT_THROW(bench::load_latency_ns(32, true), std::invalid_argument);
}

// The targets are read from the largest mesh's records and sweeps, with the bound's direction;
// a ratio that was not measured (0) is no verdict, and other meshes' records do not count.
TEST(BenchSuite, TargetsAreCheckedAgainstTheLargestMeshsRecords) {
  bench::SuiteResult r;
  auto record = [](std::int64_t sites, const char* plane, const char* backend, double ms, double to_vtk,
                   double to_serial) {
    bench::Record x;
    x.sites = sites;
    x.plane = plane;
    x.backend = backend;
    x.median_ms = ms;
    x.ratio_to_vtk = to_vtk;
    x.ratio_to_serial = to_serial;
    return x;
  };
  r.records = {record(6500, "w=2.9", "opencl", 0.5, 9.0, 3.0),  // the paper's size: not a target's
               record(bench::kTargetSites, "w=2.9", "opencl", 6.5, 5.0, 2.6),
               record(bench::kTargetSites, "w=6.6", "serial", 0.45, 20.0, 0.0),
               record(bench::kTargetSites, "oblique", "opencl", 12.0, 0.0, 1.5)};
  bench::SweepFigure sweep;
  sweep.sites = bench::kTargetSites;
  sweep.backend = "serial";
  sweep.ratio = 2.1;
  r.sweeps = {sweep};
  r.records[2].ratio_to_vtk_tree = 0.8;  // slower than VTK with its scalar tree
  const std::vector<bench::TargetCheck> t = bench::check_targets(r);
  // w=2.9 ms, VTK and serial ratios; w=6.6 serial ms; the serial sweep; w=6.6 serial against
  // VTK's scalar tree
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t[0].value, 6.5);
  EXPECT_TRUE(t[0].met);   // 6.5 <= 7
  EXPECT_DOUBLE_EQ(t[1].value, 5.0);
  EXPECT_FALSE(t[1].met);  // 5.0 < 6
  EXPECT_TRUE(t[2].met);   // 2.6 >= 2.5
  EXPECT_EQ(t[3].spec.plane, "w=6.6");
  EXPECT_FALSE(t[3].met);  // 0.45 > 0.4
  EXPECT_EQ(t[4].spec.plane, "sweep");
  EXPECT_TRUE(t[4].met);   // 2.1 >= 2
  EXPECT_EQ(t[1].text(), "w=2.9 opencl VTK ms / ms 5.00 (>= 6.0): not met");
  EXPECT_EQ(bench::to_json(t[4])["met"], true);
  EXPECT_EQ(t[5].spec.plane, "w=6.6");
  EXPECT_FALSE(t[5].met);  // 0.8 < 1
  EXPECT_EQ(t[5].text(), "w=6.6 serial VTK scalar tree ms / ms 0.80 (>= 1.0): not met");
  EXPECT_TRUE(bench::check_targets(bench::SuiteResult{}).empty());
}

// A scaling child's output is read back record by record; its other figures are skipped (a
// target line once stopped the whole bench), and a broken line names its source.
TEST(BenchSuite, ChildOutputIsReadAsSliceRecordsOnly) {
  bench::Record x;
  x.sites = 800000;
  x.plane = "w=2.9";
  x.backend = "opencl";
  x.median_ms = 9.5;
  bench::TargetCheck t;
  t.spec = bench::targets()[0];
  const std::string text = bench::to_json(x).dump() + "\n" + bench::to_json(t).dump() + "\n\n" +
                           bench::to_json(bench::LatencyFigure{4096, 5.0}).dump() + "\n";
  const std::vector<bench::Record> back = bench::records_from_json_lines(text, "a test");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].plane, "w=2.9");
  EXPECT_DOUBLE_EQ(back[0].median_ms, 9.5);
  try {
    bench::records_from_json_lines("{\"sites\": 1}\n", "a test");
    FAIL() << "an incomplete record was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a test"), std::string::npos) << e.what();
  }
}

TEST(BenchSuite, CachedMeshIsMeshedOnceThenLoaded) {
  const std::string dir = std::string(HS_TEST_TMP) + "/bench-cache";
  fs::remove_all(dir);
  const TetComplex a = bench::cached_mesh(dir, {600, 2});
  const std::string path = dir + "/torus3_600_seed2.hsc";
  ASSERT_TRUE(fs::exists(path));
  const auto stamp = fs::last_write_time(path);
  const TetComplex b = bench::cached_mesh(dir, {600, 2});
  EXPECT_EQ(fs::last_write_time(path), stamp);
  EXPECT_EQ(a.tet_vertices, b.tet_vertices);
}

TEST(Perf, TimeRepeatedOrdersItsFigures) {
  int calls = 0;
  const Timing t = time_repeated(5, [&] { ++calls; });
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(t.repeat, 5);
  EXPECT_LE(t.min_ms, t.median_ms);
  EXPECT_LE(t.median_ms, t.max_ms);
  EXPECT_EQ(time_repeated(0, [&] { ++calls; }).repeat, 1);  // at least once
}

}  // namespace
