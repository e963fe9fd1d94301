// Complex files: round trip bit for bit; damaged, truncated and wrong-version files refused.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "files/checksum.h"
#include "complex/complex_file.h"
#include "complex/vtu_export.h"
#include "test_support.h"

namespace hs {
namespace {

namespace fs = std::filesystem;

std::string tmp(const std::string& name) {
  fs::create_directories(HS_TEST_TMP);
  return std::string(HS_TEST_TMP) + "/" + name;
}

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}
void write_bytes(const std::string& path, const std::vector<char>& b) {
  std::ofstream f(path, std::ios::binary);
  f.write(b.data(), std::streamsize(b.size()));
}

void expect_refused(const std::string& path, const std::string& fragment) {
  try {
    load_complex(path);
    FAIL() << "loaded a bad file";
  } catch (const FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(ComplexFile, RoundTripIsBitForBit) {
  for (const TetComplex* c : {&test::torus3(1200), &test::sphere3(2)}) {
    const std::string a = tmp("a.hsc"), b = tmp("b.hsc");
    save_complex(*c, a);
    const TetComplex d = load_complex(a);
    EXPECT_EQ(d.provenance, c->provenance);
    EXPECT_EQ(d.tet_vertices, c->tet_vertices);
    EXPECT_EQ(d.adj, c->adj);
    ASSERT_EQ(d.pmt.size(), c->pmt.size());
    EXPECT_EQ(0, std::memcmp(d.pmt.data(), c->pmt.data(), d.pmt.size()));
    ASSERT_EQ(d.position.size(), c->position.size());
    EXPECT_EQ(0, std::memcmp(d.position.data(), c->position.data(), d.position.size() * 16));
    EXPECT_EQ(d.param.size(), c->param.size());
    EXPECT_EQ(d.normal4.size(), c->normal4.size());
    save_complex(d, b);
    EXPECT_EQ(read_bytes(a), read_bytes(b));
  }
}

TEST(ComplexFile, TruncatedCorruptedAndWrongVersionAreRefused) {
  const std::string good = tmp("good.hsc"), bad = tmp("bad.hsc");
  save_complex(test::torus3(600), good);
  const std::vector<char> bytes = read_bytes(good);

  write_bytes(bad, std::vector<char>(bytes.begin(), bytes.end() - 10));
  expect_refused(bad, "truncated");
  write_bytes(bad, std::vector<char>(bytes.begin(), bytes.begin() + 20));
  expect_refused(bad, "truncated");

  std::vector<char> b = bytes;
  b[bytes.size() / 2] ^= 0x10;
  write_bytes(bad, b);
  expect_refused(bad, "checksum");

  b = bytes;
  b[8] = 9;  // version
  write_bytes(bad, b);
  expect_refused(bad, "version");

  b = bytes;
  b[0] = 'X';
  write_bytes(bad, b);
  expect_refused(bad, "magic");

  b = bytes;
  b.push_back(0);
  write_bytes(bad, b);
  expect_refused(bad, "unexpected bytes");

  expect_refused(tmp("missing.hsc"), "cannot open");
}

TEST(ComplexFile, IndexOutOfRangeIsRefusedEvenWithAValidChecksum) {
  TetComplex c = test::torus3(600);
  c.adj[17] = static_cast<std::int32_t>(c.num_tets() + 5);
  const std::string path = tmp("range.hsc");
  save_complex(c, path);
  expect_refused(path, "adj");
  c = test::torus3(600);
  c.tet_vertices[3] = -4;
  save_complex(c, path);
  expect_refused(path, "tet_vertices");
}

TEST(ComplexFile, FailedWriteLeavesNoFile) {
  const std::string dir = tmp("no-such-dir/deeper");
  EXPECT_THROW(save_complex(test::torus3(600), dir + "/x.hsc"), FileError);
  EXPECT_FALSE(fs::exists(dir + "/x.hsc"));
  // A writer that fails half way leaves neither the target nor its temporary.
  const std::string half_dir = tmp("half");
  fs::remove_all(half_dir);
  fs::create_directories(half_dir);
  const std::string target = half_dir + "/half.hsc";
  EXPECT_THROW(write_file_atomically(target, [](std::ostream& f) {
                 f << "partial";
                 throw FileError("x", "simulated failure");
               }),
               FileError);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(half_dir)) << "a temporary was left behind";
}

TEST(ComplexFile, VtuIsWellFormedUnstructuredGrid) {
  const TetComplex& c = test::torus3(600);
  const std::string path = tmp("t.vtu");
  write_vtu(c, path);
  const std::vector<char> b = read_bytes(path);
  const std::string head(b.begin(), b.begin() + std::min<std::size_t>(b.size(), 2000));
  EXPECT_EQ(head.rfind("<?xml", 0), 0u);
  EXPECT_NE(head.find("NumberOfCells=\"" + std::to_string(c.num_tets()) + "\""), std::string::npos);
  EXPECT_NE(head.find("Name=\"R4\" NumberOfComponents=\"4\""), std::string::npos);
  const std::string tail(b.end() - 40, b.end());
  EXPECT_NE(tail.find("</VTKFile>"), std::string::npos);
  // Appended blocks: the first block's byte count is 16 per vertex (the R4 array).
  const std::size_t at = head.find("encoding=\"raw\">") + 15;
  ASSERT_EQ(head.find('_', at), at + 4);  // newline and indent, then the underscore
  const std::size_t start = at + 5;
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, b.data() + start, 8);
  EXPECT_EQ(bytes, 16u * std::uint64_t(c.num_vertices()));
}

}  // namespace
}  // namespace hs
