// The commands' work as library calls (host/jobs): what they report, write and refuse.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "complex/complex_file.h"
#include "files/error.h"
#include "jobs/info_job.h"
#include "jobs/mesh_job.h"
#include "jobs/selfcheck_job.h"
#include "jobs/slice_job.h"
#include "jobs/timeline_job.h"
#include "test_support.h"

namespace hs {
namespace {

namespace fs = std::filesystem;

std::string job_dir(const std::string& name) {
  const std::string d = std::string(HS_TEST_TMP) + "/jobs-" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The 3-sphere cut by w = d, |d| < 1: each section is one round 2-sphere (Euler 2, watertight,
// oriented), reported in the order asked, each file written, with the sweep's ParaView
// collection; the reports say the same in JSON and in text.
TEST(SliceJob, ReportsAndWritesEverySectionOfASweep) {
  const std::string dir = job_dir("sweep");
  SliceJob job;
  job.file = dir + "/s.hsc";
  save_complex(test::sphere3(2), job.file);
  job.offsets = {-0.5, 0.0, 0.5};
  job.output = dir + "/cut.vtp";
  job.engine.backend = Backend::Serial;
  std::vector<SectionReport> got;
  std::vector<nlohmann::ordered_json> json;
  run_slice_job(job, [&](const SectionReport& r) {
    got.push_back(r);
    json.push_back(to_json(r));
    EXPECT_NE(describe(r).find("Euler characteristic 2, 1 components, watertight, oriented"), std::string::npos)
        << describe(r);
  });
  ASSERT_EQ(got.size(), 3u);
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].offset, job.offsets[k]);
    EXPECT_EQ(got[k].topology.euler, 2);
    EXPECT_EQ(got[k].topology.components, 1);
    EXPECT_TRUE(got[k].topology.watertight);
    EXPECT_TRUE(got[k].topology.oriented);
    EXPECT_EQ(got[k].backend, "serial");
    EXPECT_EQ(json[k]["euler"], 2);
    EXPECT_EQ(json[k]["offset"], job.offsets[k]);
    EXPECT_FALSE(json[k].contains("embedded"));  // no --crossings
    EXPECT_TRUE(fs::exists(dir + "/cut_000" + std::to_string(k) + ".vtp"));
  }
  EXPECT_TRUE(fs::exists(dir + "/cut.pvd"));
}

// --isovalues on a complex that is not a field's graph is refused before anything is written;
// so is a bad hyperplane, before any slice.
TEST(SliceJob, RefusesIsovaluesOffAGraphAndABadHyperplaneBeforeWriting) {
  const std::string dir = job_dir("refused");
  SliceJob job;
  job.file = dir + "/s.hsc";
  save_complex(test::sphere3(1), job.file);
  job.output = dir + "/cut.ply";
  job.isovalues = true;
  int sections = 0;
  EXPECT_THROW(run_slice_job(job, [&](const SectionReport&) { ++sections; }), ArgumentError);
  job.isovalues = false;
  job.normal = {0, 0, 0, 0};
  EXPECT_THROW(run_slice_job(job, [&](const SectionReport&) { ++sections; }), ArgumentError);
  EXPECT_EQ(sections, 0);
  EXPECT_FALSE(fs::exists(dir + "/cut.ply"));
}

// The 3-sphere swept along w: a minimum and a maximum (indices 0 and 3), and between them one
// 2-sphere; Morse's bookkeeping holds; the JSON and the text say so.
TEST(TimelineJob, TheThreeSphereHasTwoCriticalPointsAndASphereBetween) {
  const std::string dir = job_dir("timeline");
  TimelineJob job;
  job.file = dir + "/s.hsc";
  save_complex(test::sphere3(2), job.file);
  job.engine.backend = Backend::Serial;
  const TimelineReport r = run_timeline_job(job);
  ASSERT_EQ(r.timeline.critical.size(), 2u);
  EXPECT_EQ(r.timeline.critical.front().index, 0);
  EXPECT_EQ(r.timeline.critical.back().index, 3);
  ASSERT_EQ(r.timeline.merged.size(), 3u);
  EXPECT_EQ(r.timeline.merged[1].shape.euler, 2);
  EXPECT_EQ(r.timeline.merged[1].shape.components.size(), 1u);
  EXPECT_TRUE(r.timeline.disagreements.empty());
  const nlohmann::ordered_json j = to_json(r);
  EXPECT_EQ(j["critical"].size(), 2u);
  EXPECT_EQ(j["timeline"][1]["euler"], 2);
  EXPECT_TRUE(j["bookkeeping"]["holds"]);
  EXPECT_NE(describe(r).find("Morse's bookkeeping holds at every event"), std::string::npos) << describe(r);
  job.options.min_persistence = 1.0;
  EXPECT_THROW(run_timeline_job(job), ArgumentError);
}

// What info says of the Klein bottle times a circle: closed, non-orientable, with a loop of
// tetrahedra that reverses orientation, valid; and of a file that is not a complex: FileError.
TEST(InfoJob, SummarizesANonOrientableComplexAndRefusesAFileThatIsNotOne) {
  const std::string dir = job_dir("info");
  save_complex(test::klein3(2000), dir + "/k.hsc");
  const ComplexSummary s = summarize_complex(dir + "/k.hsc");
  EXPECT_TRUE(s.validation.ok) << s.validation.error;
  const nlohmann::ordered_json j = to_json(s);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["orientable"], false);
  EXPECT_GT(j["orientation_loop_length"].get<std::size_t>(), 1u);
  EXPECT_EQ(j["euler"], 0);
  EXPECT_EQ(j["valid"], true);
  EXPECT_GT(j["quality"]["dihedral_min_deg"].get<double>(), 0.0);
  EXPECT_EQ(j["quality"]["dihedral_min_deg"], s.quality.min_dihedral);
  EXPECT_NE(describe(s).find("shape in R^4: smallest dihedral angle"), std::string::npos) << describe(s);
  EXPECT_NE(describe(s).find("non-orientable"), std::string::npos) << describe(s);
  EXPECT_NE(describe(s).find("orientation reverses around a loop of"), std::string::npos);
  {
    std::ofstream(dir + "/bad.hsc") << "not a complex";
  }
  EXPECT_THROW(summarize_complex(dir + "/bad.hsc"), FileError);
}

// A mesh job writes the complex and its .vtu together, and reports the topology the file has;
// a level the job refuses writes nothing.
TEST(MeshJob, WritesTheComplexAndItsVtuTogetherOrNothing) {
  const std::string dir = job_dir("mesh");
  MeshJob job;
  job.model = "sphere3";
  job.level = 1;
  job.output = dir + "/s.hsc";
  job.vtu = dir + "/s.vtu";
  const MeshResult r = run_mesh_job(job);
  EXPECT_TRUE(r.report.topology.closed);
  EXPECT_EQ(r.report.topology.euler, 0);
  EXPECT_EQ(load_complex(job.output).num_tets(), r.complex.num_tets());
  EXPECT_TRUE(fs::exists(job.vtu));
  EXPECT_EQ(to_json(r)["tets"], r.complex.num_tets());
  EXPECT_NE(describe(r).find("closed, orientable"), std::string::npos) << describe(r);
  job.level = 7;
  job.output = dir + "/t.hsc";
  job.vtu = dir + "/t.vtu";
  EXPECT_THROW(run_mesh_job(job), ArgumentError);
  EXPECT_FALSE(fs::exists(job.output));
  EXPECT_FALSE(fs::exists(job.vtu));
}

// The round 3-sphere is embedded: no pair meets, and the report says so; a bound below one pair
// is refused before any search.
TEST(SelfCheckJob, TheThreeSphereIsEmbedded) {
  const std::string dir = job_dir("selfcheck");
  SelfCheckJob job;
  job.file = dir + "/s.hsc";
  save_complex(test::sphere3(1), job.file);
  job.engine.backend = Backend::Serial;
  double estimated = -1;
  job.estimate = [&](double pairs) { estimated = pairs; };
  const SelfCheckResult r = run_selfcheck_job(job);
  EXPECT_GE(estimated, 0.0);
  EXPECT_TRUE(r.check.embedded());
  EXPECT_EQ(to_json(r)["pairs"], 0);
  EXPECT_EQ(describe(r).rfind(job.file + ": embedded", 0), 0u) << describe(r);
  job.max_pairs = 0.5;
  EXPECT_THROW(run_selfcheck_job(job), ArgumentError);
}

}  // namespace
}  // namespace hs
