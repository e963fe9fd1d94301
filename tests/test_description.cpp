// Models from description files (meshing/description.h): the shipped examples mesh, the
// 3-torus's description gives the built-in torus3's complex and Plates, and every problem of
// a file is one error naming the file, the key and, for formulas, the position.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "files/atomic_file.h"
#include "complex/validate.h"
#include "engine/engine.h"
#include "meshing/description.h"
#include "meshing/mesher.h"
#include "test_support.h"

namespace hs {
namespace {

std::string models(const std::string& name) { return std::string(HS_SOURCE_DIR) + "/mesh/models/" + name; }

TetComplex mesh_file(const std::string& file, std::int64_t sites, const std::map<std::string, double>& params = {}) {
  SiteOptions o;
  o.sites = sites;
  o.seed = test::seed();
  return mesh_model(load_model_description(file, params), o);
}

TEST(Description, Torus3FromItsDescriptionIsTheBuiltInTorus3) {
  const TetComplex d = mesh_file(models("torus3.toml"), 6500);
  const TetComplex& b = test::torus3(6500);
  EXPECT_NEAR(double(d.num_tets()), double(b.num_tets()), 0.01 * double(b.num_tets()));
  auto ed = make_engine(d, {Backend::Serial});
  auto eb = make_engine(b, {Backend::Serial});
  for (int k = 0; k < 8; ++k) {  // the Plates: w0 = 0.1 .. 6.6
    const Hyperplane h = Hyperplane::make({0, 0, 0, 1}, 0.1 + 6.5 * k / 7.0);
    Surface sd, sb;
    ed->slice(h, sd);
    eb->slice(h, sb);
    const SurfaceTopology td = analyze(sd), tb = analyze(sb);
    EXPECT_EQ(td.euler, tb.euler) << "plate " << k + 1;
    EXPECT_EQ(td.components, tb.components) << "plate " << k + 1;
    EXPECT_TRUE(td.watertight) << "plate " << k + 1;
  }
}

TEST(Description, TheShippedExamplesMeshWithTheirTopology) {
  const Validation k = validate(mesh_file(models("klein3.toml"), 4000));
  ASSERT_TRUE(k.ok) << k.error;
  EXPECT_FALSE(k.topology.orientable);
  EXPECT_TRUE(k.topology.closed);
  const Validation g = validate(mesh_file(models("graph3.toml"), 3000, {{"h", 1.5}}));
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_EQ(g.topology.euler, 1);  // a ball
  EXPECT_EQ(g.topology.boundary_euler, 2);
}

// The thickened Clifford torus T^2 x [-1, 1] (boundary: two tori): w = 0 cuts it in two
// annuli (psi = 0 and pi, each a circle times an interval), w = 1 in one annulus, w = 1.5
// misses it; both paths give the same triangles.
TEST(Description, TheThickenedTorusHasAnnuliForSections) {
  const TetComplex c = mesh_file(models("thick_torus.toml"), 5000);
  const Validation v = validate(c);
  ASSERT_TRUE(v.ok) << v.error;
  EXPECT_EQ(v.topology.euler, 0);
  EXPECT_EQ(v.topology.boundary_euler, 0);  // two tori
  auto serial = make_engine(c, {Backend::Serial});
  auto opencl = make_engine(c, {Backend::OpenCL});
  struct Expect { double w0; std::int64_t components, curves; };
  for (const Expect& e : {Expect{0.0, 2, 4}, Expect{0.3, 2, 4}, Expect{1.0, 1, 2}, Expect{1.5, 0, 0}}) {
    Surface a, b;
    serial->slice(Hyperplane::make({0, 0, 0, 1}, e.w0), a);
    opencl->slice(Hyperplane::make({0, 0, 0, 1}, e.w0), b);
    EXPECT_EQ(a.triangles, b.triangles) << e.w0;
    const SurfaceTopology top = analyze(b);
    EXPECT_EQ(top.components, e.components) << e.w0;
    EXPECT_EQ(top.boundary_curves, e.curves) << e.w0;
    EXPECT_EQ(top.euler, 0) << e.w0;
    EXPECT_TRUE(top.orientable) << e.w0;
  }
}

// Writes a description with one line replaced (or added), for the error cases.
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(models("torus3.toml"));
  std::string text{std::istreambuf_iterator<char>(in), {}};
  if (!from.empty()) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  } else {
    text += to;
  }
  const std::string path = std::string(HS_TEST_TMP) + "/desc-" + name + ".toml";
  std::filesystem::create_directories(HS_TEST_TMP);
  std::ofstream(path) << text;
  return path;
}

TEST(Description, EveryProblemNamesTheFileTheKeyAndThePosition) {
  struct Case { std::string name, from, to, says; std::map<std::string, double> params; };
  const Case cases[] = {
      {"syntax", "a = 4.0", "a = = 4.0", "line 6", {}},
      {"unknown-key", "name = \"torus3 from its description\"", "name = \"t\"\ncolour = \"red\"", "colour: unknown key", {}},
      {"formula", "z = \"sin(theta)\"", "z = \"sin(theta\"", "immersion.z", {}},
      {"formula-position", "z = \"sin(theta)\"", "z = \"sin(theta) +* 2\"", "position", {}},
      {"unknown-variable", "z = \"sin(theta)\"", "z = \"sin(phi)\"", "immersion.z", {}},
      {"empty-range", "range = [\"0\", \"2*_pi\"]\nfaces = \"periodic\"\n\n[[axis]]\nname = \"psi\"",
       "range = [\"1\", \"1\"]\nfaces = \"periodic\"\n\n[[axis]]\nname = \"psi\"", "axis[0].range", {}},
      {"require", "", "", "the 2-tori would cross the alpha-axis", {{"a", 2.5}}},
      {"mismatch", "z = \"sin(theta)\"", "z = \"theta\"", "phi differs on the identified theta faces", {}},
      {"flip", "faces = \"periodic\"", "faces = \"flip omega\"", "flip needs another axis", {}},
      {"override", "", "", "declares no parameter 'c'", {{"c", 1.0}}},
      {"missing", "[immersion]", "[immersion_]", "unknown key", {}},
  };
  for (const Case& c : cases) {
    const std::string path = variant(c.name, c.from, c.to);
    try {
      load_model_description(path, c.params);
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const FileError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path, 0), 0u) << c.name << ": " << what;
      EXPECT_NE(what.find(c.says), std::string::npos) << c.name << ": " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << c.name << ": " << what;
    }
  }
  EXPECT_THROW(load_model_description(std::string(HS_TEST_TMP) + "/no-such.toml"), FileError);
}

}  // namespace
}  // namespace hs
