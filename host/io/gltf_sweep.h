// A sweep of sections as one glTF 2.0 file (.glb, or .gltf with its buffer as a data URI), for
// the web and for Blender: one node per offset with its mesh (POSITION, NORMAL, COLOR_0, and
// the orientation angle as TEXCOORD_0 = (angle / pi, 0.5), as in the PLY), the hyperplane of
// each offset in the node's extras, and an animation that shows one node at a time: each
// offset for kGltfFrameSeconds, by KHR_node_visibility (animated through KHR_animation_pointer)
// and, for viewers that lack it, by the node's scale (1 while shown, 0 otherwise). The mesh
// data is quantized (KHR_mesh_quantization: positions as int16 in each frame's box, on a child
// node whose transform undoes it; normals as int8; the angle's coordinate as uint16) and
// compressed by meshoptimizer (EXT_meshopt_compression, both required: the fallback buffer
// holds no bytes; the triangles in order, though its index codec may rotate a triangle's
// corners, keeping its winding); the animation's few bytes are not. Without compression the
// engine's floats are written as they are, on the frame's node. The document
// is built and serialized by
// tinygltf; the buffers' compressed form, which tinygltf cannot express, is set in its JSON.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "engine/surface.h"
#include "files/atomic_file.h"
#include "io/surface_writers.h"

namespace hs {

inline constexpr double kGltfFrameSeconds = 0.1;

// What a node's extras say of its section: the labels its other files have (numbers, 4-vectors
// as arrays, texts).
using GltfFrameLabels = SectionLabels;

// Whether this build writes glTF (HS_WITH_GLTF).
bool gltf_available();

// Collects the sections of a sweep, each compressed as it is added, and writes them as one
// file. Throws FileError (files/error.h) where the file cannot be written, std::runtime_error
// where meshoptimizer refuses a buffer, std::logic_error in a build without glTF.
class GltfSweep {
 public:
  // compress: the meshes meshopt-compressed (EXT_meshopt_compression, required); false: plain
  // buffers any glTF reader takes, about twice the size.
  explicit GltfSweep(bool compress = true);
  ~GltfSweep();
  GltfSweep(const GltfSweep&) = delete;
  GltfSweep& operator=(const GltfSweep&) = delete;

  // One frame: the section (its vertices, normals, colours and triangles are copied, compressed).
  void add(const Surface& s, const GltfFrameLabels& labels);
  std::size_t frames() const;
  // The file, .glb (binary) or .gltf (JSON), by the rules of files/atomic_file.h (into `set`).
  void write(const std::string& path, OutputSet* set = nullptr) const;

 private:
  struct Data;
  std::unique_ptr<Data> data_;
};

// .glb or .gltf.
bool is_gltf_path(const std::string& path);

}  // namespace hs
