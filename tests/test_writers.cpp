// Surface writers: files read back and checked against the surface.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "hyperslice.h"
#include "test_support.h"

namespace hs {
namespace {

std::string tmp(const std::string& name) {
  std::filesystem::create_directories(HS_TEST_TMP);
  return std::string(HS_TEST_TMP) + "/" + name;
}

const Surface& section() {
  static Surface s;
  if (s.num_triangles() == 0) make_engine(test::sphere3(3), {Backend::Serial})->slice(Hyperplane::make({1, 2, 3, 4}, 0.2), s);
  return s;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

TEST(Writers, PlyReadsBackExactly) {
  const Surface& s = section();
  const std::string path = tmp("s.ply");
  write_ply(s, path);
  const std::string bytes = slurp(path);
  const std::size_t end = bytes.find("end_header\n") + 11;
  const std::string header = bytes.substr(0, end);
  EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos);
  EXPECT_NE(header.find("element vertex " + std::to_string(s.num_vertices()) + "\n"), std::string::npos);
  EXPECT_NE(header.find("element face " + std::to_string(s.num_triangles()) + "\n"), std::string::npos);
  EXPECT_NE(header.find("property float angle\nproperty float u\nproperty float v\nproperty float s\nproperty float t\n"),
            std::string::npos);
  ASSERT_EQ(bytes.size(), end + 47 * s.num_vertices() + 13 * s.num_triangles());
  const char* p = bytes.data() + end;
  for (std::size_t v = 0; v < s.num_vertices(); ++v, p += 47) {
    float f[6], angle, uv[4];
    std::memcpy(f, p, 24);
    std::memcpy(&angle, p + 27, 4);
    std::memcpy(uv, p + 31, 16);
    ASSERT_NEAR(uv[0] * 3.14159265f, angle, 1e-6f);  // the angle survives readers that keep only u, v
    ASSERT_EQ(uv[1], 0.5f);
    ASSERT_EQ(uv[2], uv[0]);  // and those that keep only s, t
    ASSERT_EQ(uv[3], 0.5f);
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(f[k], s.position[v][k]);
      ASSERT_EQ(f[3 + k], s.normal[v][k]);
      ASSERT_EQ(static_cast<unsigned char>(p[24 + k]), (s.rgba[v] >> (8 * k)) & 255);
    }
    ASSERT_EQ(angle, s.normal[v].w);
  }
  for (std::size_t t = 0; t < s.num_triangles(); ++t, p += 13) {
    ASSERT_EQ(p[0], 3);
    std::uint32_t idx[3];
    std::memcpy(idx, p + 1, 12);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(idx[k], s.triangles[3 * t + k]);
  }
}

TEST(Writers, ObjHasVerticesNormalsAndOneBasedFaces) {
  const Surface& s = section();
  const std::string path = tmp("s.obj");
  write_obj(s, path);
  std::ifstream f(path);
  std::string line;
  std::size_t v = 0, vn = 0, vt = 0, faces = 0;
  while (std::getline(f, line)) {
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    if (tag == "v") {
      float x, y, z;
      in >> x >> y >> z;
      ASSERT_NEAR(x, s.position[v].x, 1e-6f);
      ++v;
    } else if (tag == "vn") {
      ++vn;
    } else if (tag == "vt") {
      float u, w;
      in >> u >> w;
      ASSERT_NEAR(u * 3.14159265f, s.normal[vt].w, 1e-5f);
      ++vt;
    } else if (tag == "f") {
      std::string a;
      for (int k = 0; k < 3; ++k) {
        in >> a;
        const std::string id = std::to_string(s.triangles[3 * faces + k] + 1);
        ASSERT_EQ(a, id + "/" + id + "/" + id);  // position, texture coordinate, normal
      }
      ++faces;
    }
  }
  EXPECT_EQ(v, s.num_vertices());
  EXPECT_EQ(vn, s.num_vertices());
  EXPECT_EQ(vt, s.num_vertices());
  EXPECT_EQ(faces, s.num_triangles());
}

TEST(Writers, VtpIsPolyDataWithTheArrays) {
  const Surface& s = section();
  const std::string path = tmp("s.vtp");
  write_vtp(s, path);
  const std::string b = slurp(path);
  EXPECT_EQ(b.rfind("<?xml", 0), 0u);
  EXPECT_NE(b.find("NumberOfPoints=\"" + std::to_string(s.num_vertices()) + "\""), std::string::npos);
  EXPECT_NE(b.find("NumberOfPolys=\"" + std::to_string(s.num_triangles()) + "\""), std::string::npos);
  for (const char* name : {"Name=\"Normals\"", "Name=\"angle\"", "Name=\"rgb\"", "Name=\"connectivity\""})
    EXPECT_NE(b.find(name), std::string::npos) << name;
  EXPECT_NE(b.find("</VTKFile>"), std::string::npos);
}

// The one-header library API, as its comment shows it.
TEST(Writers, TheLibraryApiSlicesAndWrites) {
  const std::string path = tmp("api.hsc");
  save_complex(test::sphere3(2), path);
  TetComplex c = load_complex(path);
  auto engine = make_engine(c, {Backend::OpenCL});
  Surface s;
  engine->slice(Hyperplane::make({0, 0, 0, 1}, 0.2), s);
  EXPECT_EQ(analyze(s).euler, 2);
  write_surface(s, tmp("api.ply"));
  EXPECT_TRUE(std::filesystem::exists(tmp("api.ply")));
}

TEST(Writers, BadExtensionAndUnwritablePath) {
  EXPECT_THROW(write_surface(section(), tmp("s.stl")), std::invalid_argument);
  EXPECT_THROW(write_surface(section(), tmp("nope/deeper/s.ply")), FileError);
  EXPECT_FALSE(std::filesystem::exists(tmp("nope/deeper/s.ply")));
}

}  // namespace
}  // namespace hs
