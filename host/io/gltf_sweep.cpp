#include "io/gltf_sweep.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#if HS_HAVE_GLTF
#include <meshoptimizer.h>
#include <tiny_gltf.h>
#endif

#include "files/error.h"

namespace hs {

bool is_gltf_path(const std::string& path) {
  auto ends = [&](const char* tail) {
    const std::size_t n = std::strlen(tail);
    return path.size() >= n && path.compare(path.size() - n, n, tail) == 0;
  };
  return ends(".glb") || ends(".gltf");
}

bool gltf_available() { return HS_HAVE_GLTF != 0; }

namespace {

// One attribute or index stream of a frame: its raw size and its meshopt encoding.
struct Stream {
  std::size_t count = 0, stride = 0;  // elements (vertices, or indices) and bytes each
  std::vector<unsigned char> encoded;  // meshopt's encoding, or the raw bytes uncompressed
  std::size_t raw_bytes() const { return count * stride; }
};

struct Frame {
  std::size_t vertices = 0, triangles = 0;
  Stream position, normal, colour, uv, index;
  glm::dvec3 lo{0.0}, hi{0.0};
  // Quantized (compressed sweeps): positions are centre + step * q for int16 q, what the mesh's
  // node's translation and uniform scale say; qlo, qhi the accessor's bounds in q.
  bool quantized = false;
  glm::dvec3 centre{0.0};
  double step = 1.0;
  std::array<int, 3> qlo{}, qhi{};
  GltfFrameLabels labels;
};

}  // namespace

struct GltfSweep::Data {
  bool compress = true;
  std::vector<Frame> frames;
};

GltfSweep::GltfSweep(bool compress) : data_(std::make_unique<Data>()) { data_->compress = compress; }
GltfSweep::~GltfSweep() = default;
std::size_t GltfSweep::frames() const { return data_->frames.size(); }

#if HS_HAVE_GLTF

namespace {

std::size_t aligned4(std::size_t n) { return (n + 3) & ~std::size_t(3); }

Stream encode_vertices(const void* data, std::size_t count, std::size_t stride, bool compress) {
  Stream s;
  s.count = count;
  s.stride = stride;
  if (!compress) {
    s.encoded.assign(static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + count * stride);
    return s;
  }
  s.encoded.resize(meshopt_encodeVertexBufferBound(count, stride));
  s.encoded.resize(meshopt_encodeVertexBuffer(s.encoded.data(), s.encoded.size(), data, count, stride));
  if (s.encoded.empty()) throw std::runtime_error("meshoptimizer could not encode a vertex stream");
  return s;
}

Stream encode_indices(const std::vector<std::uint32_t>& indices, std::size_t vertices, bool compress) {
  Stream s;
  s.count = indices.size();
  s.stride = 4;
  if (!compress) {
    const unsigned char* c = reinterpret_cast<const unsigned char*>(indices.data());
    s.encoded.assign(c, c + 4 * indices.size());
    return s;
  }
  s.encoded.resize(meshopt_encodeIndexBufferBound(indices.size(), vertices));
  s.encoded.resize(meshopt_encodeIndexBuffer(s.encoded.data(), s.encoded.size(), indices.data(), indices.size()));
  if (s.encoded.empty()) throw std::runtime_error("meshoptimizer could not encode an index stream");
  return s;
}

tinygltf::Value number_array(std::initializer_list<double> xs) {
  tinygltf::Value::Array a;
  for (const double x : xs) a.emplace_back(x);
  return tinygltf::Value(a);
}

}  // namespace

void GltfSweep::add(const Surface& s, const GltfFrameLabels& labels) {
  // The versions the extension's decoders read (EXT_meshopt_compression: vertex 0, index 1).
  meshopt_encodeVertexVersion(0);
  meshopt_encodeIndexVersion(1);
  Frame f;
  f.vertices = s.num_vertices();
  f.triangles = s.num_triangles();
  f.labels = labels;
  if (f.triangles > 0) {
    const std::size_t V = f.vertices;
    std::vector<float> xyz(3 * V), nrm(3 * V), uv(2 * V);
    std::vector<std::uint32_t> rgba(V);
    f.lo = glm::dvec3(std::numeric_limits<double>::max());
    f.hi = glm::dvec3(-std::numeric_limits<double>::max());
    for (std::size_t v = 0; v < V; ++v) {
      for (int k = 0; k < 3; ++k) {
        xyz[3 * v + k] = s.position[v][k];
        nrm[3 * v + k] = s.normal[v][k];
        f.lo[k] = std::min(f.lo[k], double(s.position[v][k]));
        f.hi[k] = std::max(f.hi[k], double(s.position[v][k]));
      }
      uv[2 * v] = s.normal[v].w / 3.14159265f;
      uv[2 * v + 1] = 0.5f;
      rgba[v] = s.rgba[v] | 0xFF000000u;  // 0xAABBGGRR: bytes R, G, B, A in memory, as COLOR_0 wants
    }
    const bool z = data_->compress;
    if (z) {
      // KHR_mesh_quantization, as gltfpack writes a sweep for the web: positions as int16 in the
      // frame's box (a step of at most 1/65534 of its largest side), normals as int8, the
      // angle's coordinate as uint16; each stream padded to 4 bytes, as the extension asks.
      f.quantized = true;
      f.centre = 0.5 * (f.lo + f.hi);
      const double half = 0.5 * std::max({f.hi.x - f.lo.x, f.hi.y - f.lo.y, f.hi.z - f.lo.z});
      f.step = half > 0.0 ? half / 32767.0 : 1.0;
      std::vector<std::int16_t> qxyz(4 * V, 0);
      std::vector<std::int8_t> qn(4 * V, 0);
      std::vector<std::uint16_t> quv(2 * V, 32768);
      for (int k = 0; k < 3; ++k) f.qlo[k] = 32767, f.qhi[k] = -32767;
      auto clamp = [](double x, double lo, double hi) { return std::min(hi, std::max(lo, x)); };
      for (std::size_t v = 0; v < V; ++v) {
        for (int k = 0; k < 3; ++k) {
          const int q = static_cast<int>(std::lround(clamp((double(xyz[3 * v + k]) - f.centre[k]) / f.step, -32767, 32767)));
          qxyz[4 * v + k] = static_cast<std::int16_t>(q);
          f.qlo[k] = std::min(f.qlo[k], q);
          f.qhi[k] = std::max(f.qhi[k], q);
          qn[4 * v + k] = static_cast<std::int8_t>(std::lround(clamp(double(nrm[3 * v + k]), -1, 1) * 127.0));
        }
        quv[2 * v] = static_cast<std::uint16_t>(std::lround(clamp(double(uv[2 * v]), 0, 1) * 65535.0));
      }
      f.position = encode_vertices(qxyz.data(), V, 8, z);
      f.normal = encode_vertices(qn.data(), V, 4, z);
      f.uv = encode_vertices(quv.data(), V, 4, z);
    } else {
      f.position = encode_vertices(xyz.data(), V, 12, z);
      f.normal = encode_vertices(nrm.data(), V, 12, z);
      f.uv = encode_vertices(uv.data(), V, 8, z);
    }
    f.colour = encode_vertices(rgba.data(), V, 4, z);
    f.index = encode_indices(s.triangles, V, z);
  }
  data_->frames.push_back(std::move(f));
}

void GltfSweep::write(const std::string& path, OutputSet* set) const {
  const std::vector<Frame>& frames = data_->frames;
  const std::size_t K = frames.size();
  if (K == 0) throw std::logic_error("a glTF sweep of no section");
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "hyperslice";
  std::vector<unsigned char> bin;  // buffer 0: the compressed streams, then the animation
  std::size_t fallback = 0;        // buffer 1's length: the streams uncompressed, no bytes stored
  std::vector<std::pair<int, nlohmann::ordered_json>> compressed;  // each view's extension
  const bool compress = data_->compress;
  auto add_view = [&](const Stream& s, bool indices) {
    tinygltf::BufferView v;
    v.buffer = compress ? 1 : 0;
    v.byteOffset = compress ? fallback : bin.size();
    v.byteLength = s.raw_bytes();
    if (!indices) v.byteStride = s.stride;
    v.target = indices ? TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER : TINYGLTF_TARGET_ARRAY_BUFFER;
    if (compress)
      compressed.push_back({static_cast<int>(m.bufferViews.size()),
                          {{"buffer", 0},
                           {"byteOffset", bin.size()},
                           {"byteLength", s.encoded.size()},
                           {"byteStride", s.stride},
                           {"count", s.count},
                           {"mode", indices ? "TRIANGLES" : "ATTRIBUTES"}}});
    bin.insert(bin.end(), s.encoded.begin(), s.encoded.end());
    bin.resize(aligned4(bin.size()), 0);
    fallback = aligned4(fallback + s.raw_bytes());
    m.bufferViews.push_back(v);
    return static_cast<int>(m.bufferViews.size() - 1);
  };
  auto add_accessor = [&](int view, int component, int type, std::size_t count, bool normalized = false) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = component;
    a.type = type;
    a.count = count;
    a.normalized = normalized;
    m.accessors.push_back(a);
    return static_cast<int>(m.accessors.size() - 1);
  };
  tinygltf::Scene scene;
  std::vector<tinygltf::Node> holders;  // the quantized meshes' nodes, after the K frames'
  for (std::size_t k = 0; k < K; ++k) {
    const Frame& f = frames[k];
    tinygltf::Node node;
    tinygltf::Value::Object extras;
    for (const auto& [name, x] : f.labels.numbers) extras[name] = tinygltf::Value(x);
    for (const auto& [name, v] : f.labels.vectors) extras[name] = number_array({v.x, v.y, v.z, v.w});
    for (const auto& [name, t] : f.labels.texts) extras[name] = tinygltf::Value(t);
    node.extras = tinygltf::Value(extras);
    std::ostringstream name;
    name << "section " << k;
    node.name = name.str();
    node.scale = k == 0 ? std::vector<double>{1, 1, 1} : std::vector<double>{0, 0, 0};
    tinygltf::Value::Object visibility;
    visibility["visible"] = tinygltf::Value(k == 0);
    node.extensions["KHR_node_visibility"] = tinygltf::Value(visibility);
    if (f.triangles > 0) {
      tinygltf::Primitive p;
      p.mode = TINYGLTF_MODE_TRIANGLES;
      const bool q = f.quantized;
      const int pos = add_accessor(add_view(f.position, false),
                                   q ? TINYGLTF_COMPONENT_TYPE_SHORT : TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                   f.vertices);
      if (q) {
        m.accessors[pos].minValues = {double(f.qlo[0]), double(f.qlo[1]), double(f.qlo[2])};
        m.accessors[pos].maxValues = {double(f.qhi[0]), double(f.qhi[1]), double(f.qhi[2])};
      } else {
        m.accessors[pos].minValues = {f.lo.x, f.lo.y, f.lo.z};
        m.accessors[pos].maxValues = {f.hi.x, f.hi.y, f.hi.z};
      }
      p.attributes["POSITION"] = pos;
      p.attributes["NORMAL"] = add_accessor(add_view(f.normal, false),
                                            q ? TINYGLTF_COMPONENT_TYPE_BYTE : TINYGLTF_COMPONENT_TYPE_FLOAT,
                                            TINYGLTF_TYPE_VEC3, f.vertices, q);
      p.attributes["COLOR_0"] = add_accessor(add_view(f.colour, false), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                             TINYGLTF_TYPE_VEC4, f.vertices, true);
      p.attributes["TEXCOORD_0"] = add_accessor(add_view(f.uv, false),
                                                q ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                TINYGLTF_TYPE_VEC2, f.vertices, q);
      p.indices = add_accessor(add_view(f.index, true), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                               f.index.count);
      tinygltf::Mesh mesh;
      mesh.name = node.name;
      mesh.primitives.push_back(p);
      m.meshes.push_back(mesh);
      if (q) {
        // The mesh on a child whose transform undoes the quantization: the frame's own node
        // keeps its animated scale (the visibility fallback) and its labels.
        tinygltf::Node holder;
        holder.name = node.name + " (quantized)";
        holder.mesh = static_cast<int>(m.meshes.size() - 1);
        holder.translation = {f.centre.x, f.centre.y, f.centre.z};
        holder.scale = {f.step, f.step, f.step};
        holders.push_back(holder);
        node.children.push_back(static_cast<int>(K + holders.size() - 1));
      } else {
        node.mesh = static_cast<int>(m.meshes.size() - 1);
      }
    }
    m.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(k));
  }
  for (tinygltf::Node& h : holders) m.nodes.push_back(std::move(h));
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  // The animation: key times k * kGltfFrameSeconds for k = 0 .. K; node k shown from its time to
  // the next (the last to the end). Raw data in buffer 0, after the streams.
  auto raw_view = [&](const void* data, std::size_t bytes) {
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bin.size();
    v.byteLength = bytes;
    const unsigned char* c = static_cast<const unsigned char*>(data);
    bin.insert(bin.end(), c, c + bytes);
    bin.resize(aligned4(bin.size()), 0);
    m.bufferViews.push_back(v);
    return static_cast<int>(m.bufferViews.size() - 1);
  };
  std::vector<float> times(K + 1);
  for (std::size_t j = 0; j <= K; ++j) times[j] = static_cast<float>(double(j) * kGltfFrameSeconds);
  const int time_accessor = add_accessor(raw_view(times.data(), 4 * times.size()), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                         TINYGLTF_TYPE_SCALAR, K + 1);
  m.accessors[time_accessor].minValues = {0.0};
  m.accessors[time_accessor].maxValues = {double(times.back())};
  tinygltf::Animation animation;
  animation.name = "sweep";
  std::vector<int> visibility_samplers;
  for (std::size_t k = 0; k < K; ++k) {
    std::vector<float> scale(3 * (K + 1));
    std::vector<std::uint8_t> shown(K + 1);
    for (std::size_t j = 0; j <= K; ++j) {
      shown[j] = j == k || (j == K && k == K - 1);
      for (int c = 0; c < 3; ++c) scale[3 * j + c] = shown[j] ? 1.0f : 0.0f;
    }
    tinygltf::AnimationSampler by_scale, by_visibility;
    by_scale.input = by_visibility.input = time_accessor;
    by_scale.interpolation = by_visibility.interpolation = "STEP";
    by_scale.output = add_accessor(raw_view(scale.data(), 4 * scale.size()), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                   TINYGLTF_TYPE_VEC3, K + 1);
    by_visibility.output = add_accessor(raw_view(shown.data(), shown.size()), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                        TINYGLTF_TYPE_SCALAR, K + 1);
    animation.samplers.push_back(by_scale);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size() - 1);
    channel.target_node = static_cast<int>(k);
    channel.target_path = "scale";
    animation.channels.push_back(channel);
    animation.samplers.push_back(by_visibility);
    visibility_samplers.push_back(static_cast<int>(animation.samplers.size() - 1));
  }
  m.animations.push_back(animation);
  m.buffers.resize(compress ? 2 : 1);
  m.extensionsUsed = {"KHR_node_visibility", "KHR_animation_pointer"};
  if (compress) {
    m.extensionsUsed.insert(m.extensionsUsed.begin(), {"EXT_meshopt_compression", "KHR_mesh_quantization"});
    m.extensionsRequired = {"EXT_meshopt_compression", "KHR_mesh_quantization"};
  }

  tinygltf::TinyGLTF writer;
  std::ostringstream text;
  if (!writer.WriteGltfSceneToStream(&m, text, false, false))
    throw FileError(path, "tinygltf could not serialize the glTF document");
  // What tinygltf cannot say: a buffer whose bytes are elsewhere (the GLB's chunk, or a data
  // URI written here) and the fallback buffer that has a length but no bytes; the buffer
  // views' compressed form (tinygltf 2.7 writes no extensions of a buffer view); the visibility
  // channels, which target a JSON pointer rather than a node's path.
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text.str());
  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  nlohmann::ordered_json buffer0 = {{"byteLength", bin.size()}};
  if (!binary) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string uri = "data:application/octet-stream;base64,";
    uri.reserve(uri.size() + 4 * (bin.size() + 2) / 3);
    for (std::size_t i = 0; i < bin.size(); i += 3) {
      const std::uint32_t x = (std::uint32_t(bin[i]) << 16) | (i + 1 < bin.size() ? std::uint32_t(bin[i + 1]) << 8 : 0u) |
                              (i + 2 < bin.size() ? std::uint32_t(bin[i + 2]) : 0u);
      uri += digits[(x >> 18) & 63];
      uri += digits[(x >> 12) & 63];
      uri += i + 1 < bin.size() ? digits[(x >> 6) & 63] : '=';
      uri += i + 2 < bin.size() ? digits[x & 63] : '=';
    }
    buffer0["uri"] = uri;
  }
  j["buffers"] = nlohmann::ordered_json::array({buffer0});
  if (compress)
    j["buffers"].push_back({{"byteLength", std::max<std::size_t>(fallback, 4)},
                            {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
  for (const auto& [view, ext] : compressed) j["bufferViews"][view]["extensions"]["EXT_meshopt_compression"] = ext;
  for (std::size_t k = 0; k < K; ++k)
    j["animations"][0]["channels"].push_back(
        {{"sampler", visibility_samplers[k]},
         {"target",
          {{"path", "pointer"},
           {"extensions",
            {{"KHR_animation_pointer", {{"pointer", "/nodes/" + std::to_string(k) + "/extensions/KHR_node_visibility/visible"}}}}}}}});
  std::string json = j.dump();
  const FileWriter emit = [&](std::ostream& out) {
    if (!binary) {
      out << json;
      return;
    }
    json.resize(aligned4(json.size()), ' ');
    const std::uint32_t header[3] = {0x46546C67u, 2u, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size())};
    const std::uint32_t json_chunk[2] = {static_cast<std::uint32_t>(json.size()), 0x4E4F534Au};
    const std::uint32_t bin_chunk[2] = {static_cast<std::uint32_t>(bin.size()), 0x004E4942u};
    out.write(reinterpret_cast<const char*>(header), sizeof header);
    out.write(reinterpret_cast<const char*>(json_chunk), sizeof json_chunk);
    out.write(json.data(), static_cast<std::streamsize>(json.size()));
    out.write(reinterpret_cast<const char*>(bin_chunk), sizeof bin_chunk);
    out.write(reinterpret_cast<const char*>(bin.data()), static_cast<std::streamsize>(bin.size()));
  };
  if (set) set->add(path, emit);
  else write_file_atomically(path, emit);
}

#else

void GltfSweep::add(const Surface&, const GltfFrameLabels&) {
  throw std::logic_error("this build writes no glTF (configured with -DHS_WITH_GLTF=OFF)");
}
void GltfSweep::write(const std::string&, OutputSet*) const {
  throw std::logic_error("this build writes no glTF (configured with -DHS_WITH_GLTF=OFF)");
}

#endif

}  // namespace hs
