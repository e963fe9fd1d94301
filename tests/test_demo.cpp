// The Plates demo as a library (demo/plates.h): its files, its table, and the table against an
// independent slice of the complex it saved.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "complex/complex_file.h"
#include "demo/plates.h"

namespace {

namespace fs = std::filesystem;

TEST(Demo, PlateOffsetsAreThePapers) {
  const std::vector<double> w = hs::plate_offsets();
  ASSERT_EQ(w.size(), 8u);
  EXPECT_DOUBLE_EQ(w.front(), 0.1);
  EXPECT_NEAR(w.back(), 6.6, 1e-12);
  for (std::size_t k = 1; k < w.size(); ++k) EXPECT_NEAR(w[k] - w[k - 1], 6.5 / 7.0, 1e-12);
}

TEST(Demo, RunPlatesWritesEveryFileAndItsRowsMatchTheSavedComplex) {
  hs::PlatesOptions o;
  o.output = std::string(HS_TEST_TMP) + "/demo-lib";
  fs::remove_all(o.output);
  o.sites = 1200;
  o.width = 128;
  o.height = 96;
  o.backend = hs::Backend::Serial;
  const hs::PlatesResult r = hs::run_plates(o);
  ASSERT_EQ(r.rows.size(), 8u);
  for (int k = 1; k <= 8; ++k) EXPECT_TRUE(fs::exists(r.folder + "plate_" + std::to_string(k) + ".png")) << k;
  for (const char* f : {"plates.png", "plates.md", "plates.json", "torus3.hsc"}) EXPECT_TRUE(fs::exists(r.folder + f)) << f;
  std::ifstream in(r.folder + "plates.json");
  const auto j = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  ASSERT_EQ(j["plates"].size(), 8u);
  // The rows are the sections of the complex the demo saved, sliced again by the other path.
  const hs::TetComplex c = hs::load_complex(r.folder + "torus3.hsc");
  EXPECT_EQ(j["tets"].get<std::int64_t>(), c.num_tets());
  auto engine = hs::make_engine(c, {hs::Backend::OpenCL});
  hs::Surface s;
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    engine->slice(hs::Hyperplane::make({0, 0, 0, 1}, r.rows[k].offset), s);
    const hs::SurfaceTopology top = hs::analyze(s);
    EXPECT_EQ(r.rows[k].active, static_cast<std::int64_t>(s.active_tets.size())) << k;
    EXPECT_EQ(r.rows[k].triangles, static_cast<std::int64_t>(s.num_triangles())) << k;
    EXPECT_EQ(r.rows[k].euler, top.euler) << k;
    EXPECT_EQ(j["plates"][k]["triangles"].get<std::int64_t>(), r.rows[k].triangles) << k;
  }
  EXPECT_NE(r.markdown.find("| 4 |"), std::string::npos);
}

}  // namespace
