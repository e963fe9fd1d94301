// Sweeps as glTF 2.0 (io/gltf_sweep.h), read back without trusting the writer: the GLB container
// and its JSON parsed here, every mesh stream decoded by meshoptimizer's own decoder
// (EXT_meshopt_compression) and compared with the engine's sections, the hyperplane of each node
// in its extras, and the animation showing each node alone over its interval, by
// KHR_node_visibility and by the scale-0 fallback.
#include <gtest/gtest.h>

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <tiny_gltf.h>

#if HS_WITH_VTK
#include <vtkCompositeDataIterator.h>
#include <vtkGLTFReader.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#endif

#include "cli_support.h"
#include "engine/engine.h"
#include "io/gltf_sweep.h"
#include "test_support.h"

namespace hs {
namespace {

struct Glb {
  nlohmann::json json;
  std::vector<unsigned char> bin;
};

Glb read_glb(const std::string& path) {
  const std::string bytes = test::slurp(path);
  Glb g;
  std::uint32_t header[3], chunk[2];
  EXPECT_GE(bytes.size(), 28u);
  std::memcpy(header, bytes.data(), 12);
  EXPECT_EQ(header[0], 0x46546C67u);  // "glTF"
  EXPECT_EQ(header[1], 2u);
  EXPECT_EQ(header[2], bytes.size());
  std::memcpy(chunk, bytes.data() + 12, 8);
  EXPECT_EQ(chunk[1], 0x4E4F534Au);  // "JSON"
  EXPECT_EQ(chunk[0] % 4, 0u);
  g.json = nlohmann::json::parse(bytes.substr(20, chunk[0]));
  const std::size_t at = 20 + chunk[0];
  std::memcpy(chunk, bytes.data() + at, 8);
  EXPECT_EQ(chunk[1], 0x004E4942u);  // "BIN\0"
  g.bin.assign(bytes.begin() + static_cast<std::ptrdiff_t>(at + 8), bytes.begin() + static_cast<std::ptrdiff_t>(at + 8 + chunk[0]));
  return g;
}

// The bytes of accessor a, decoded from its view's compressed form.
std::vector<unsigned char> decoded(const Glb& g, int accessor) {
  const nlohmann::json& a = g.json["accessors"][accessor];
  const nlohmann::json& view = g.json["bufferViews"][a["bufferView"].get<int>()];
  const nlohmann::json& ext = view["extensions"]["EXT_meshopt_compression"];
  EXPECT_EQ(view["buffer"], 1);  // the fallback, which holds no bytes
  const std::size_t count = ext["count"], stride = ext["byteStride"];
  EXPECT_EQ(count, a["count"].get<std::size_t>());
  std::vector<unsigned char> out(count * stride);
  const unsigned char* src = g.bin.data() + ext["byteOffset"].get<std::size_t>();
  const std::size_t size = ext["byteLength"];
  int rc = -1;
  if (ext["mode"] == "ATTRIBUTES") rc = meshopt_decodeVertexBuffer(out.data(), count, stride, src, size);
  else if (ext["mode"] == "TRIANGLES") rc = meshopt_decodeIndexBuffer(out.data(), count, stride, src, size);
  EXPECT_EQ(rc, 0) << "accessor " << accessor;
  return out;
}

template <class T>
std::vector<T> as(const std::vector<unsigned char>& bytes) {
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

TEST(Gltf, ASweepDecodesToTheEnginesSectionsOneShownAtATime) {
  if (!gltf_available()) GTEST_SKIP() << "built without glTF";
  const TetComplex& c = test::torus3(2000);
  auto engine = make_engine(c, {Backend::Serial});
  std::vector<Surface> sections;
  GltfSweep sweep;
  const std::vector<double> offsets = {-7.5, -2.9, 0.0, 2.9, 6.6};  // the first cuts nothing
  for (const double d : offsets) {
    const Hyperplane h = Hyperplane::make({0, 0, 1, 1}, d);
    sections.emplace_back();
    engine->slice(h, sections.back());
    GltfFrameLabels labels;
    labels.numbers.push_back({"offset", d});
    labels.vectors.push_back({"unit_normal", glm::dvec4(h.normal)});
    sweep.add(sections.back(), labels);
  }
  const std::string path = test::dir() + "/sweep.glb";
  sweep.write(path);
  const Glb g = read_glb(path);
  EXPECT_EQ(g.json["asset"]["version"], "2.0");
  EXPECT_EQ(g.json["extensionsRequired"], nlohmann::json::array({"EXT_meshopt_compression", "KHR_mesh_quantization"}));
  std::size_t meshes = 0;
  for (const Surface& s : sections) meshes += s.num_triangles() > 0;
  ASSERT_EQ(g.json["nodes"].size(), offsets.size() + meshes);  // a frame's node, and a child for each mesh
  ASSERT_EQ(g.json["scenes"][0]["nodes"].size(), offsets.size());
  EXPECT_TRUE(g.json["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"].get<bool>());
  EXPECT_FALSE(g.json["buffers"][1].contains("uri"));
  EXPECT_EQ(g.json["buffers"][0]["byteLength"].get<std::size_t>(), g.bin.size());
  std::size_t compressed = 0, raw = 0;
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const nlohmann::json& node = g.json["nodes"][k];
    EXPECT_EQ(node["extras"]["offset"].get<double>(), offsets[k]);
    EXPECT_NEAR(node["extras"]["unit_normal"][3].get<double>(), std::sqrt(0.5), 1e-7);
    const Surface& s = sections[k];
    if (s.num_triangles() == 0) {
      EXPECT_FALSE(node.contains("mesh")) << k;
      continue;
    }
    ASSERT_GT(s.num_triangles(), 100u) << k;
    // The mesh on the frame's child, whose translation and uniform scale undo the quantization.
    ASSERT_FALSE(node.contains("mesh")) << k;
    ASSERT_EQ(node["children"].size(), 1u) << k;
    const nlohmann::json& holder = g.json["nodes"][node["children"][0].get<int>()];
    const double step = holder["scale"][0];
    EXPECT_EQ(holder["scale"][1].get<double>(), step);
    EXPECT_EQ(holder["scale"][2].get<double>(), step);
    const nlohmann::json& p = g.json["meshes"][holder["mesh"].get<int>()]["primitives"][0];
    const std::vector<std::int16_t> xyz = as<std::int16_t>(decoded(g, p["attributes"]["POSITION"]));
    const std::vector<std::int8_t> nrm = as<std::int8_t>(decoded(g, p["attributes"]["NORMAL"]));
    const std::vector<std::uint32_t> rgba = as<std::uint32_t>(decoded(g, p["attributes"]["COLOR_0"]));
    const std::vector<std::uint16_t> uv = as<std::uint16_t>(decoded(g, p["attributes"]["TEXCOORD_0"]));
    const std::vector<std::uint32_t> indices = as<std::uint32_t>(decoded(g, p["indices"]));
    ASSERT_EQ(xyz.size(), 4 * s.num_vertices());
    // Within half a step of the engine's positions (the step at most 1/65534 of the box's
    // largest side), half an int8 step of its normals, half a uint16 step of the angle.
    float box = 0.0f;
    for (int i = 0; i < 3; ++i) {
      float lo = s.position[0][i], hi = lo;
      for (std::size_t v = 0; v < s.num_vertices(); ++v) lo = std::min(lo, s.position[v][i]), hi = std::max(hi, s.position[v][i]);
      box = std::max(box, hi - lo);
    }
    EXPECT_LE(step, box / 65534.0 * (1 + 1e-9));
    for (std::size_t v = 0; v < s.num_vertices(); ++v) {
      for (int i = 0; i < 3; ++i) {
        const double x = holder["translation"][i].get<double>() + step * xyz[4 * v + i];
        ASSERT_NEAR(x, s.position[v][i], 0.5 * step + 1e-6) << k << ", vertex " << v;
        ASSERT_NEAR(nrm[4 * v + i] / 127.0, s.normal[v][i], 0.5 / 127.0 + 1e-6);
      }
      ASSERT_EQ(rgba[v], s.rgba[v] | 0xFF000000u);
      ASSERT_NEAR(uv[2 * v] / 65535.0, s.normal[v].w / 3.14159265, 0.5 / 65535.0 + 1e-6);
    }
    // The same triangles in the same order, each with its winding (meshopt's index codec may
    // rotate a triangle's corners, which keeps it).
    auto rotated = [](std::vector<std::uint32_t> t) {
      for (std::size_t f = 0; 3 * f < t.size(); ++f) {
        std::uint32_t* x = &t[3 * f];
        while (x[0] > x[1] || x[0] > x[2]) std::rotate(x, x + 1, x + 3);
      }
      return t;
    };
    EXPECT_EQ(rotated(indices), rotated(s.triangles)) << k;
    const nlohmann::json& a = g.json["accessors"][p["attributes"]["POSITION"].get<int>()];
    for (int i = 0; i < 3; ++i) {
      int lo = xyz[i], hi = xyz[i];
      for (std::size_t v = 0; v < s.num_vertices(); ++v) lo = std::min<int>(lo, xyz[4 * v + i]), hi = std::max<int>(hi, xyz[4 * v + i]);
      EXPECT_EQ(a["min"][i].get<double>(), double(lo));
      EXPECT_EQ(a["max"][i].get<double>(), double(hi));
    }
    for (const char* attr : {"POSITION", "NORMAL", "COLOR_0", "TEXCOORD_0"}) {
      const nlohmann::json& view = g.json["bufferViews"][g.json["accessors"][p["attributes"][attr].get<int>()]["bufferView"].get<int>()];
      compressed += view["extensions"]["EXT_meshopt_compression"]["byteLength"].get<std::size_t>();
      raw += view["byteLength"].get<std::size_t>();
    }
  }
  EXPECT_LT(compressed, raw);  // meshopt's vertex codec pays on sections
  // The animation: node k shown on [k, k + 1) frames, by visibility and by scale.
  const nlohmann::json& anim = g.json["animations"][0];
  int pointers = 0, scales = 0;
  for (const nlohmann::json& ch : anim["channels"]) {
    const nlohmann::json& sampler = anim["samplers"][ch["sampler"].get<int>()];
    EXPECT_EQ(sampler["interpolation"], "STEP");
    const nlohmann::json& out = g.json["accessors"][sampler["output"].get<int>()];
    const nlohmann::json& view = g.json["bufferViews"][out["bufferView"].get<int>()];
    const unsigned char* bytes = g.bin.data() + view.value("byteOffset", 0);
    int node = -1;
    std::vector<bool> shown;
    if (ch["target"]["path"] == "scale") {
      ++scales;
      node = ch["target"]["node"];
      for (std::size_t j = 0; j < out["count"].get<std::size_t>(); ++j) {
        float x;
        std::memcpy(&x, bytes + 12 * j, 4);
        shown.push_back(x == 1.0f);
      }
    } else {
      ++pointers;
      const std::string pointer = ch["target"]["extensions"]["KHR_animation_pointer"]["pointer"];
      node = std::stoi(pointer.substr(7));
      EXPECT_EQ(pointer, "/nodes/" + std::to_string(node) + "/extensions/KHR_node_visibility/visible");
      for (std::size_t j = 0; j < out["count"].get<std::size_t>(); ++j) shown.push_back(bytes[j] == 1);
    }
    ASSERT_EQ(shown.size(), offsets.size() + 1);
    for (std::size_t j = 0; j < offsets.size(); ++j) EXPECT_EQ(shown[j], int(j) == node) << "node " << node << ", key " << j;
  }
  EXPECT_EQ(scales, int(offsets.size()));
  EXPECT_EQ(pointers, int(offsets.size()));
}

TEST(Gltf, TheCommandWritesOneFileForTheSweepOrRefuses) {
  if (!gltf_available()) GTEST_SKIP() << "built without glTF";
  const std::string d = test::dir();
  ASSERT_EQ(test::run("mesh --sites 1500 -q -o " + d + "/g.hsc").rc, 0);
  test::Result r = test::run("slice " + d + "/g.hsc --sweep 0.5:6.5:7 -o " + d + "/g.glb --json");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(d + "/g.glb"));
  EXPECT_FALSE(std::filesystem::exists(d + "/g_0000.glb"));
  const Glb g = read_glb(d + "/g.glb");
  EXPECT_EQ(g.json["scenes"][0]["nodes"].size(), 7u);  // a node per offset (each with its mesh's child)
  EXPECT_EQ(g.json["nodes"][6]["extras"]["offset"].get<double>(), 6.5);
  // .gltf: the same document, its buffer a data URI.
  ASSERT_EQ(test::run("slice " + d + "/g.hsc --sweep 0.5:6.5:7 -o " + d + "/g.gltf").rc, 0);
  const nlohmann::json j = nlohmann::json::parse(test::slurp(d + "/g.gltf"));
  EXPECT_EQ(j["buffers"][0]["uri"].get<std::string>().rfind("data:application/octet-stream;base64,", 0), 0u);
  EXPECT_EQ(j["nodes"], g.json["nodes"]);
  // Refused before any work, nothing written.
  r = test::run("slice " + d + "/g.hsc --offset 2.9 --crossings -o " + d + "/c.glb");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.err.find("no self-intersection curves"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(d + "/c.glb"));
  r = test::run("slice " + d + "/g.hsc --offset 2.9 -o " + d + "/no/such/x.glb");
  EXPECT_NE(r.rc, 0);
}

// --no-compress: plain buffers, which any glTF reader takes: tinygltf's loader and VTK's
// vtkGLTFReader read every section's triangles.
TEST(Gltf, UncompressedSweepsAreReadByTinygltfAndVtk) {
  if (!gltf_available()) GTEST_SKIP() << "built without glTF";
  const std::string d = test::dir();
  ASSERT_EQ(test::run("mesh --sites 1500 -q -o " + d + "/u.hsc").rc, 0);
  const test::Result one = test::run("slice " + d + "/u.hsc --sweep 0.5:6.5:4 --json");
  ASSERT_EQ(one.rc, 0) << one.err;
  std::vector<int> triangles;
  std::istringstream lines(one.out);
  for (std::string line; std::getline(lines, line);) triangles.push_back(nlohmann::json::parse(line)["triangles"]);
  ASSERT_EQ(triangles.size(), 4u);
  ASSERT_EQ(test::run("slice " + d + "/u.hsc --sweep 0.5:6.5:4 --no-compress -o " + d + "/u.glb").rc, 0);
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, d + "/u.glb")) << err;
  EXPECT_TRUE(m.extensionsRequired.empty());
  ASSERT_EQ(m.nodes.size(), 4u);
  int total = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const tinygltf::Primitive& p = m.meshes[m.nodes[k].mesh].primitives[0];
    EXPECT_EQ(m.accessors[p.indices].count, 3u * triangles[k]) << k;
    EXPECT_EQ(m.nodes[k].scale[0], k == 0 ? 1.0 : 0.0);
    total += triangles[k];
  }
  EXPECT_GT(std::filesystem::file_size(d + "/u.glb"), 0u);
#if HS_WITH_VTK
  vtkNew<vtkGLTFReader> reader;
  reader->SetFileName((d + "/u.glb").c_str());
  reader->Update();
  vtkMultiBlockDataSet* out = reader->GetOutput();
  ASSERT_NE(out, nullptr);
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(out->NewIterator());
  vtkIdType polys = 0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    if (auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject())) polys += pd->GetNumberOfPolys();
  EXPECT_EQ(polys, total);
#endif
}

}  // namespace
}  // namespace hs
