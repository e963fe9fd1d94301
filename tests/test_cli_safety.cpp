// Safety of the command line on hostile files, hostile outputs and hostile numbers: one line
// and a non-zero exit for what is refused, and nothing replaced that is not a regular file,
// nothing half written, nothing left behind.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "complex/complex_file.h"
#include "test_support.h"

namespace {

using namespace hs::test;
namespace fs = std::filesystem;

// A sphere3 complex whose gluings point at tetrahedron 0: checksum right, topology wrong.
std::string hostile_file() {
  hs::TetComplex c = hs::test::sphere3(1);
  std::fill(c.adj.begin(), c.adj.end(), 0);
  const std::string path = dir() + "/hostile.hsc";
  hs::save_complex(c, path);
  return path;
}

bool left_temporaries(const std::string& folder) {
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().filename().string().rfind(".hs-", 0) == 0) return true;
  return false;
}

TEST(CliSafety, HostileFilesAreRefusedInOneLineByEveryCommand) {
  const std::string file = hostile_file();
  for (const std::string& cmd : {"slice " + file, "slice " + file + " --backend serial", "validate " + file,
                                 "info " + file}) {
    const Result r = run(cmd);
    EXPECT_EQ(r.rc, 1) << cmd << ": " << r.err;
    if (cmd.rfind("info", 0) != 0) {
      EXPECT_EQ(lines(r.err), 1) << cmd << ": " << r.err;
      EXPECT_NE(r.err.find("tetrahedron"), std::string::npos) << cmd << ": " << r.err;
    }
  }
  Result r = run("info " + file + " --json");
  EXPECT_EQ(r.rc, 1);
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["valid"], false);
  EXPECT_NE(j["error"].get<std::string>().find("tetrahedron"), std::string::npos);
  // A file that cannot be read at all still gives JSON.
  for (const char* c : {"info", "validate"}) {
    r = run(std::string(c) + " " + dir() + "/absent.hsc --json");
    EXPECT_EQ(r.rc, 1) << c;
    j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["valid"], false) << c;
    EXPECT_NE(j["error"].get<std::string>().find("absent.hsc"), std::string::npos) << c;
  }
}

TEST(CliSafety, NonRegularInputsAreRefusedAtOnce) {
  const std::string fifo = dir() + "/pipe.hsc";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const char* c : {"info", "validate", "slice"}) {
    const Result r = run(std::string("timeout 20 ") + HS_BINARY + " " + c + " " + fifo, false);
    EXPECT_EQ(r.rc, 1) << c << ": " << r.err;  // not 124: it did not block
    EXPECT_NE(r.err.find("not a regular file (a FIFO)"), std::string::npos) << c << ": " << r.err;
  }
  const Result r = run("info " + dir());
  EXPECT_NE(r.err.find("a directory"), std::string::npos) << r.err;
}

TEST(CliSafety, OutputsReplaceOnlyRegularFilesAndKeepTheirPermissions) {
  const std::string d = dir();
  // A character device is written through, never replaced.
  Result r = run("mesh --model sphere3 --level 1 -q -o /dev/null");
  EXPECT_EQ(r.rc, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  // A device that fails to take the bytes is an error.
  r = run("mesh --model sphere3 --level 1 -q -o /dev/full");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("No space left"), std::string::npos) << r.err;
  // A symbolic link stays a link; its target is written.
  fs::remove(d + "/link.hsc");
  fs::remove(d + "/real.hsc");
  fs::create_symlink("real.hsc", d + "/link.hsc");
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + d + "/link.hsc").rc, 0);
  EXPECT_TRUE(fs::is_symlink(d + "/link.hsc"));
  EXPECT_TRUE(fs::is_regular_file(d + "/real.hsc"));
  // A read-only file is refused and left as it was.
  const std::string ro = d + "/ro.hsc";
  fs::remove(ro);
  std::ofstream(ro) << "keep me";
  fs::permissions(ro, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  r = run("mesh --model sphere3 --level 1 -q -o " + ro);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(ro), "keep me");
  // A 0600 file keeps 0600.
  const std::string priv = d + "/private.hsc";
  fs::remove(priv);
  std::ofstream(priv) << "old";
  fs::permissions(priv, fs::perms::owner_read | fs::perms::owner_write);
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + priv).rc, 0);
  EXPECT_EQ(fs::status(priv).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  // A directory is refused.
  r = run("mesh --model sphere3 --level 1 -q -o " + d);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  EXPECT_FALSE(left_temporaries(d));
}

TEST(CliSafety, FailedWritesLeaveNothingBehind) {
  const std::string d = dir() + "/out";
  fs::remove_all(d);
  fs::create_directories(d);
  // A file-size limit: the write fails with one line, and neither the file nor a temporary stays.
  Result r = run("mesh --model sphere3 --level 3 -q -o " + d + "/big.hsc", true, "ulimit -f 8; ");
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/big.hsc"));
  EXPECT_FALSE(left_temporaries(d));
  // --vtu that cannot be written: refused before meshing, and no .hsc appears.
  r = run("mesh --model sphere3 --level 1 -q -o " + d + "/m.hsc --vtu " + d + "/missing/m.vtu");
  EXPECT_EQ(r.rc, 1);
  EXPECT_FALSE(fs::exists(d + "/m.hsc"));
  // A sweep whose last file cannot be written leaves none of its files.
  const std::string file = d + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  std::ofstream(d + "/sw_0002.ply") << "read-only";
  fs::permissions(d + "/sw_0002.ply", fs::perms::owner_read);
  r = run("slice " + file + " --sweep -0.5:0.5:3 -o " + d + "/sw.ply");
  EXPECT_EQ(r.rc, 1);
  EXPECT_FALSE(fs::exists(d + "/sw_0000.ply"));
  EXPECT_FALSE(fs::exists(d + "/sw_0001.ply"));
  EXPECT_FALSE(left_temporaries(d));
  // A name of 250 bytes is fine: the temporary's name is short.
  const std::string long_name = d + "/" + std::string(246, 'n') + ".hsc";
  r = run("mesh --model sphere3 --level 1 -q -o " + long_name);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(fs::exists(long_name));
}

TEST(CliSafety, NumbersAreCheckedForRangeAndFiniteness) {
  const std::string file = dir() + "/s.hsc";
  ASSERT_EQ(run("mesh --model sphere3 --level 1 -q -o " + file).rc, 0);
  struct { std::string args, says; } refused[] = {
      {"slice " + file + " --normal 0,0,0,1,", "trailing comma"},
      {"slice " + file + " --normal nan,0,0,1", "is not a number"},
      {"slice " + file + " --offset 1e200", "beyond single precision"},
      {"slice " + file + " --repeat 0", "--repeat"},
      {"mesh --seed -1 -q -o " + dir() + "/x.hsc", "must not be negative"},
      {"mesh --lattice -3 -q -o " + dir() + "/x.hsc", "--lattice"},
      {"mesh --lattice 5000 -q -o " + dir() + "/x.hsc", "--lattice"},
      {"mesh --sites 100000000 -q -o " + dir() + "/x.hsc", "MiB"},
      {"mesh --model sphere3 --level 9 -q -o " + dir() + "/x.hsc", "--level"},
  };
  for (const auto& c : refused) {
    const Result r = run(c.args);
    EXPECT_NE(r.rc, 0) << c.args;
    EXPECT_EQ(lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir() + "/x.hsc"));
  // A huge normal is as good as a unit one: normalized without overflow.
  const Result a = run("slice " + file + " --offset 0.3 --normal 1e200,0,0,0 --json");
  const Result b = run("slice " + file + " --offset 0.3 --normal 1,0,0,0 --json");
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_EQ(nlohmann::json::parse(a.out)["triangles"], nlohmann::json::parse(b.out)["triangles"]);
  EXPECT_GT(nlohmann::json::parse(a.out)["triangles"].get<int>(), 0);
}

}  // namespace
