// The trust boundary's cache (complex/trusted_file.h): a file is validated once and remembered
// by its digest; a changed, crafted or forged file never skips the engine's guard; the cache's
// folder must be the user's own; --revalidate and HYPERSLICE_NO_CACHE turn it off.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "complex/complex_file.h"
#include "complex/trusted_file.h"
#include "engine/engine.h"
#include "files/error.h"
#include "test_support.h"

namespace hs {
namespace {

namespace fs = std::filesystem;

// A cache of its own for the test (XDG_CACHE_HOME, restored after), and the default policy.
class TrustedFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* old = std::getenv("XDG_CACHE_HOME");
    old_ = old ? old : "";
    had_ = old != nullptr;
    dir_ = std::string(HS_TEST_TMP) + "/trusted-" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ::setenv("XDG_CACHE_HOME", (dir_ + "/cache").c_str(), 1);
    ::unsetenv("HYPERSLICE_NO_CACHE");
    set_trust_policy({});
  }
  void TearDown() override {
    if (had_) ::setenv("XDG_CACHE_HOME", old_.c_str(), 1);
    else ::unsetenv("XDG_CACHE_HOME");
    ::unsetenv("HYPERSLICE_NO_CACHE");
    set_trust_policy({});
  }
  std::string file(const std::string& name, const TetComplex& c) {
    const std::string path = dir_ + "/" + name;
    save_complex(c, path);
    return path;
  }
  static std::vector<char> bytes_of(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  static void write(const std::string& path, const std::vector<char>& b) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(b.data(), static_cast<std::streamsize>(b.size()));
  }
  std::string dir_, old_;
  bool had_ = false;
};

TEST_F(TrustedFileTest, ValidatesOnceThenRemembersTheDigest) {
  const std::string path = file("t.hsc", test::torus3(600));
  const TrustedFile first = open_valid_complex(path);
  EXPECT_FALSE(first.cached);
  EXPECT_GT(first.validate_ms, 0.0);
  const std::string entry = validation_cache_dir() + "/" + to_hex(first.file.key()) + "-r" +
                            std::to_string(kValidationRules) + ".json";
  EXPECT_TRUE(fs::is_regular_file(entry)) << entry;
  const TrustedFile second = open_valid_complex(path);
  EXPECT_TRUE(second.cached);
  EXPECT_EQ(second.validate_ms, 0.0);
  EXPECT_EQ(second.validation.topology.euler, first.validation.topology.euler);
  EXPECT_EQ(second.validation.topology.edges, first.validation.topology.edges);
  EXPECT_EQ(second.validation.topology.orientable, first.validation.topology.orientable);
  // --revalidate: in full again, whatever the cache says.
  set_trust_policy({true, true});
  EXPECT_FALSE(open_valid_complex(path).cached);
}

// A changed byte is another digest, hence another key: the crafted file is validated, and
// refused, even though the file it came from is remembered.
TEST_F(TrustedFileTest, AChangedFileIsValidatedAgainAndRefused) {
  const std::string path = file("t.hsc", test::torus3(600));
  ASSERT_FALSE(open_valid_complex(path).cached);
  const ComplexFile f = ComplexFile::open(path);
  std::vector<char> b = bytes_of(path);
  // Tetrahedron 7's facet 0 glued to tetrahedron 7 itself, digest resealed.
  const std::size_t at = static_cast<std::size_t>(reinterpret_cast<const std::uint8_t*>(f.glue()) - f.data());
  std::uint32_t w = 0;
  std::memcpy(&w, b.data() + at + 4 * 28, 4);
  w = (7u << 5) | (w & 31u);
  std::memcpy(b.data() + at + 4 * 28, &w, 4);
  reseal_complex_file(b.data(), b.size());
  write(path, b);
  EXPECT_NE(ComplexFile::open(path).key(), f.key());
  try {
    open_valid_complex(path);
    FAIL() << "a crafted file was trusted";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("not a valid complex"), std::string::npos) << e.what();
  }
}

// Whoever forges an entry (the user themself: the folder is theirs) makes an invalid file skip
// validate(), but not the engine's guard, which runs on every complex it is given.
TEST_F(TrustedFileTest, AForgedEntryDoesNotSkipTheEnginesGuard) {
  const std::string good = file("good.hsc", test::torus3(600)), bad = dir_ + "/bad.hsc";
  const TrustedFile g = open_valid_complex(good);
  std::vector<char> b = bytes_of(good);
  const std::size_t at = static_cast<std::size_t>(reinterpret_cast<const std::uint8_t*>(g.file.tets()) - g.file.data());
  const std::int32_t id = 1 << 30;  // a vertex that is not there
  std::memcpy(b.data() + at + 4 * 5, &id, 4);
  reseal_complex_file(b.data(), b.size());
  write(bad, b);
  const ComplexFile f = ComplexFile::open(bad);
  const std::string dir = validation_cache_dir(), hex = "-r" + std::to_string(kValidationRules) + ".json";
  fs::copy_file(dir + "/" + to_hex(g.file.key()) + hex, dir + "/" + to_hex(f.key()) + hex);
  // The forged entry has the key inside it too; forge that as well.
  {
    std::ifstream in(dir + "/" + to_hex(f.key()) + hex);
    std::string text{std::istreambuf_iterator<char>(in), {}};
    text.replace(text.find(to_hex(g.file.key())), 64, to_hex(f.key()));
    std::ofstream out(dir + "/" + to_hex(f.key()) + hex, std::ios::trunc);
    out << text;
  }
  const TrustedFile t = open_valid_complex(bad);
  EXPECT_TRUE(t.cached);  // the forgery worked on the cache ...
  EXPECT_THROW(make_engine(t.file, {Backend::Serial}), std::invalid_argument);  // ... not on the guard
}

TEST_F(TrustedFileTest, AFolderOthersMayWriteIsNotTrusted) {
  const std::string path = file("t.hsc", test::torus3(600));
  ASSERT_FALSE(open_valid_complex(path).cached);
  ::chmod(validation_cache_dir().c_str(), 0777);
  EXPECT_FALSE(open_valid_complex(path).cached);
  ::chmod(validation_cache_dir().c_str(), 0700);
  EXPECT_TRUE(open_valid_complex(path).cached);
}

TEST_F(TrustedFileTest, NoCacheByEnvironmentWritesNothing) {
  ::setenv("HYPERSLICE_NO_CACHE", "1", 1);
  const std::string path = file("t.hsc", test::torus3(600));
  EXPECT_FALSE(open_valid_complex(path).cached);
  EXPECT_FALSE(open_valid_complex(path).cached);
  EXPECT_FALSE(fs::exists(validation_cache_dir()));
}

// Owner masks that leave edges without an owner (a file whose digest matches, never validated):
// validate() refuses them, and the engine given them directly refuses or slices within its
// arrays, every triangle naming a vertex of its section.
TEST_F(TrustedFileTest, WrongOwnerMasksAreRefusedOrHarmless) {
  const std::string path = file("t.hsc", test::torus3(600));
  const ComplexFile f = ComplexFile::open(path);
  std::vector<char> b = bytes_of(path);
  const std::size_t at = static_cast<std::size_t>(f.owner() - f.data());
  for (std::int64_t t = 0; t < f.num_tets(); t += 3) b[at + static_cast<std::size_t>(t)] = 0;
  reseal_complex_file(b.data(), b.size());
  write(path, b);
  EXPECT_THROW(open_valid_complex(path), FileError);
  for (const Backend backend : {Backend::Serial, Backend::OpenCL}) {
    try {
      auto e = make_engine(ComplexFile::open(path), {backend});
      Surface s;
      for (double d : {-3.0, 0.0, 2.9}) {
        try {
          e->slice(Hyperplane::make({0, 0, 0, 1}, d), s);
          for (const std::uint32_t v : s.triangles) ASSERT_LT(v, s.position.size());
        } catch (const std::invalid_argument&) {
          // refused: the masks leave an edge of this section without an owner
        }
      }
    } catch (const std::invalid_argument&) {
    }
  }
}

}  // namespace
}  // namespace hs
