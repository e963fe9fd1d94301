// Complex files: round trip bit for bit; damaged, truncated and wrong-version files refused.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "files/checksum.h"
#include "complex/complex_file.h"
#include "complex/validate.h"
#include "complex/vtu_export.h"
#include "engine/engine.h"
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
  expect_refused(bad, "digest");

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

// A file whose digest matches but whose arrays name what is not there: refused by name when
// it is made a TetComplex, and by the engine's guard when its arrays go to the engine as they lie.
TEST(ComplexFile, IndexOutOfRangeIsRefusedEvenWithAValidDigest) {
  const std::string good = tmp("range-good.hsc"), path = tmp("range.hsc");
  save_complex(test::torus3(600), good);
  const ComplexFile f = ComplexFile::open(good);
  const auto offset = [&](const void* p) {
    return static_cast<std::size_t>(static_cast<const std::uint8_t*>(p) - f.data());
  };
  std::vector<char> b = read_bytes(good);
  const std::uint32_t word = static_cast<std::uint32_t>(f.num_tets() + 5) << 5;
  std::memcpy(b.data() + offset(f.glue()) + 4 * 17, &word, 4);
  reseal_complex_file(b.data(), b.size());
  write_bytes(path, b);
  expect_refused(path, "glue");
  EXPECT_THROW(make_engine(ComplexFile::open(path)), std::invalid_argument);
  b = read_bytes(good);
  const std::int32_t id = -4;
  std::memcpy(b.data() + offset(f.tets()) + 4 * 3, &id, 4);
  reseal_complex_file(b.data(), b.size());
  write_bytes(path, b);
  expect_refused(path, "tets");
  EXPECT_THROW(make_engine(ComplexFile::open(path)), std::invalid_argument);
}

// Opened for the engine, a file leaves its params out (hashed, not kept): the same arrays
// otherwise, the same sections, and no TetComplex can be made from it by mistake.
TEST(ComplexFile, OpenedForTheEngineTheParamsAreLeftOut) {
  const std::string path = tmp("engine.hsc");
  save_complex(test::torus3(1200), path);
  const ComplexFile all = ComplexFile::open(path), engine = ComplexFile::open(path, ComplexFile::Arrays::Engine);
  ASSERT_NE(all.param(), nullptr);
  EXPECT_EQ(engine.param(), nullptr);
  EXPECT_TRUE(engine.has_param());
  EXPECT_EQ(engine.key(), all.key());
  EXPECT_EQ(0, std::memcmp(engine.tets(), all.tets(), 16 * static_cast<std::size_t>(all.num_tets())));
  EXPECT_EQ(0, std::memcmp(engine.glue(), all.glue(), 16 * static_cast<std::size_t>(all.num_tets())));
  EXPECT_THROW(engine.to_complex(), std::logic_error);
  Surface a, b;
  make_engine(all, {Backend::Serial})->slice(Hyperplane::make({0, 0, 0, 1}, 0.3), a);
  make_engine(engine, {Backend::Serial})->slice(Hyperplane::make({0, 0, 0, 1}, 0.3), b);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.position, b.position);
  // A damaged param is still found: its bytes are hashed.
  std::vector<char> bytes = read_bytes(path);
  bytes[static_cast<std::size_t>(reinterpret_cast<const std::uint8_t*>(all.param()) - all.data()) + 5] ^= 1;
  write_bytes(path, bytes);
  EXPECT_THROW(ComplexFile::open(path, ComplexFile::Arrays::Engine), FileError);
}

// Version 1 files (48-byte header, adj and pmt, a 64-bit checksum) still load, the same
// complex as their version 2 form; `upgrade` rewrites them (tests/test_cli.cpp).
TEST(ComplexFile, VersionOneFilesStillLoad) {
  const TetComplex& c = test::torus3(600);
  const std::string v1 = tmp("v1.hsc");
  write_bytes(v1, test::version1_bytes(c));
  const ComplexFile f = ComplexFile::open(v1);
  EXPECT_EQ(f.version_read(), 1u);
  const TetComplex d = f.to_complex();
  EXPECT_EQ(d.tet_vertices, c.tet_vertices);
  EXPECT_EQ(d.adj, c.adj);
  EXPECT_EQ(0, std::memcmp(d.pmt.data(), c.pmt.data(), d.pmt.size()));
  EXPECT_EQ(0, std::memcmp(d.position.data(), c.position.data(), d.position.size() * 16));
  EXPECT_EQ(d.provenance, c.provenance);
  EXPECT_TRUE(validate(d).ok) << validate(d).error;
  // The same bytes as the version 2 file of the same complex, so the same cache key.
  EXPECT_EQ(f.key(), ComplexFile::encode(c).key());
  std::vector<char> b = read_bytes(v1);
  b[b.size() / 2] ^= 0x10;
  write_bytes(v1, b);
  expect_refused(v1, "checksum");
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
  write_vtu(c, path, nullptr, VtuProjection::Xyz, false);
  const std::vector<char> b = read_bytes(path);
  const std::string head(b.begin(), b.begin() + std::min<std::size_t>(b.size(), 2000));
  EXPECT_EQ(head.rfind("<?xml", 0), 0u);
  EXPECT_NE(head.find("NumberOfCells=\"" + std::to_string(c.num_tets()) + "\""), std::string::npos);
  EXPECT_NE(head.find("Name=\"R4\" NumberOfComponents=\"4\""), std::string::npos);
  const std::string tail(b.end() - 40, b.end());
  EXPECT_NE(tail.find("</VTKFile>"), std::string::npos);
  // Appended blocks, in the reverse order of their arrays (vtk_xml.cpp says why): the first is
  // the cell types' (a byte per tetrahedron), and R4's, where its offset says, 16 per vertex.
  const std::size_t at = head.find("encoding=\"raw\">") + 15;
  ASSERT_EQ(head.find('_', at), at + 4);  // newline and indent, then the underscore
  const std::size_t start = at + 5;
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, b.data() + start, 8);
  EXPECT_EQ(bytes, std::uint64_t(c.num_tets()));
  const std::size_t r4 = head.find("offset=\"", head.find("Name=\"R4\"")) + 8;
  const std::uint64_t offset = std::stoull(head.substr(r4, head.find('"', r4) - r4));
  std::memcpy(&bytes, b.data() + start + offset, 8);
  EXPECT_EQ(bytes, 16u * std::uint64_t(c.num_vertices()));
}

// Compressed (the default), each block is vtkZLibDataCompressor's: UInt64 block count, block
// size 32768, the last partial block's size, the compressed sizes, then zlib streams; the first
// block, the cell types, inflates to a VTK_TETRA (10) per tetrahedron.
TEST(ComplexFile, CompressedVtuBlocksAreVtksZlibLayout) {
  const TetComplex& c = test::torus3(6500);
  const std::string path = tmp("z.vtu");
  write_vtu(c, path);
  const std::vector<char> b = read_bytes(path);
  const std::string head(b.begin(), b.begin() + std::min<std::size_t>(b.size(), 2000));
  EXPECT_NE(head.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  const std::size_t start = head.find("encoding=\"raw\">") + 15 + 5;
  std::uint64_t h[3];
  std::memcpy(h, b.data() + start, 24);
  const std::uint64_t T = static_cast<std::uint64_t>(c.num_tets());
  ASSERT_GT(T, 32768u);  // more than one block
  EXPECT_EQ(h[0], (T + 32767) / 32768);
  EXPECT_EQ(h[1], 32768u);
  EXPECT_EQ(h[2], T % 32768);
  std::vector<std::uint64_t> sizes(h[0]);
  std::memcpy(sizes.data(), b.data() + start + 24, 8 * h[0]);
  std::size_t at = start + 24 + 8 * h[0];
  std::string types;
  for (std::uint64_t k = 0; k < h[0]; ++k) {
    std::string block(k + 1 < h[0] || h[2] == 0 ? 32768 : h[2], '\0');
    uLongf n = static_cast<uLongf>(block.size());
    ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(block.data()), &n, reinterpret_cast<const Bytef*>(b.data() + at),
                         static_cast<uLong>(sizes[k])),
              Z_OK)
        << "block " << k;
    ASSERT_EQ(n, block.size());
    types += block;
    at += sizes[k];
  }
  EXPECT_EQ(types, std::string(T, char(10)));
}

}  // namespace
}  // namespace hs
