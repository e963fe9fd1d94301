// Regina as the oracle of the complexes' topology: the triangulation rebuilt through Regina's
// library has the homology the mathematics predicts, and the data file reads back in Regina.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regina-normal/packet/packet.h>
#include <regina-normal/triangulation/dim3.h>

#include "cli_support.h"
#include "complex/validate.h"
#include "regina/regina_export.h"
#include "test_support.h"

namespace hs {
namespace {

// H1 of the 3-torus is Z^3, of the 3-sphere 0, of the Klein bottle times a circle Z^2 + Z_2, of
// a ball 0, of the thickened torus T^2 x I Z^2, of the spun figure-8 torus (a 3-torus) Z^3:
// every shipped model. Regina's validity, orientability and closedness agree with validate().
TEST(Regina, HomologyIsWhatTheMathematicsPredicts) {
  const struct {
    const char* name;
    const TetComplex* c;
    const char* h1;
    bool closed;
  } cases[] = {
      {"torus3", &test::torus3(500), "3 Z", true},
      {"sphere3", &test::sphere3(2), "0", true},
      {"klein3", &test::klein3(1000), "2 Z + Z_2", true},
      {"graph3", &test::graph3(600), "0", false},
      {"thick_torus", &test::described("thick_torus.toml", 800), "2 Z", false},
      {"figure8_torus3", &test::described("figure8_torus3.toml", 600), "3 Z", true},
  };
  for (const auto& k : cases) {
    const ReginaSummary s = regina_summary(*k.c, false);
    EXPECT_EQ(s.homology, k.h1) << k.name;
    EXPECT_EQ(s.tetrahedra, k.c->num_tets()) << k.name;
    EXPECT_TRUE(s.valid) << k.name;
    EXPECT_EQ(s.closed, k.closed) << k.name;
    EXPECT_EQ(s.orientable, validate(*k.c).topology.orientable) << k.name;
    if (k.closed) {
      EXPECT_LT(s.simplified_tetrahedra, 20) << k.name;
    }
  }
}

// The data file opens in Regina as the same triangulation (the same isomorphism signature).
TEST(Regina, DataFileReadsBackAsTheSameTriangulation) {
  const TetComplex& c = test::sphere3(1);
  const std::string path = test::dir() + "/s1.rga";
  write_regina_file(c, path);
  const std::shared_ptr<regina::Packet> root = regina::open(path.c_str());
  ASSERT_TRUE(root) << path;
  const auto* tri = dynamic_cast<const regina::PacketOf<regina::Triangulation<3>>*>(root.get());
  ASSERT_NE(tri, nullptr);
  EXPECT_EQ(long(tri->size()), c.num_tets());
  EXPECT_EQ(tri->isoSig(), regina_summary(c, true).isosig);
  EXPECT_EQ(tri->label(), c.provenance);
}

TEST(ReginaCli, ExportPrintsHomologyIsosigAndWritesTheFile) {
  const std::string file = test::dir() + "/rs.hsc", rga = test::dir() + "/rs.rga";
  ASSERT_EQ(test::run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  auto r = test::run("export " + file + " --json --isosig --regina " + rga);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["homology_h1"], "0");
  EXPECT_EQ(j["tetrahedra"], 128);
  EXPECT_EQ(j["valid"], true);
  EXPECT_FALSE(j["isosig"].get<std::string>().empty());
  EXPECT_TRUE(std::filesystem::exists(rga));
  r = test::run("export " + file + " --isosig");
  ASSERT_EQ(r.rc, 0);
  EXPECT_EQ(r.out, j["isosig"].get<std::string>() + "\n");
  // The simplified triangulation's signature: seconds, and a triangulation of the same
  // manifold (Regina rebuilds it from the signature: the same homology, valid and closed).
  r = test::run("export " + file + " --isosig-simplified --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto k = nlohmann::json::parse(r.out);
  const std::string sig = k["isosig_simplified"];
  EXPECT_FALSE(k.contains("isosig"));
  const regina::Triangulation<3> rebuilt = regina::Triangulation<3>::fromIsoSig(sig);
  EXPECT_EQ(static_cast<long>(rebuilt.size()), k["simplified_tetrahedra"].get<long>());
  EXPECT_EQ(rebuilt.homology().str(), "0");
  EXPECT_TRUE(rebuilt.isValid() && rebuilt.isClosed());
  EXPECT_EQ(rebuilt.isoSig(), sig);
  EXPECT_LT(isosig_seconds_estimate(37000) / 60.0, 60.0);  // the README's "about an hour"
  EXPECT_GT(isosig_seconds_estimate(37000) / 60.0, 40.0);
  r = test::run("export " + test::dir() + "/none.hsc");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("none.hsc"), std::string::npos);
  r = test::run("export " + file + " --regina " + test::dir() + "/no/such/dir/x.rga");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("no/such/dir"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hs
