// The complex as the engine keeps it resident (docs/DESIGN.md, "Virtual processors": the SoA
// parallel variables), the same arrays for the sequential path and the OpenCL path. Device
// packing lives here, with the engine, not with the complex.
#pragma once

#include <cassert>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/portable.h"
#include "complex/complex.h"
#include "complex/complex_file.h"
#include "complex/device_form.h"

namespace hs {

// A resident array: read-only, either a vector of its own or a view of memory another owner
// keeps alive (a complex file's bytes), so that a loaded file's arrays reach the engine as
// they lie in the file.
template <class T>
class ResidentArray {
 public:
  ResidentArray() = default;
  explicit ResidentArray(std::vector<T> own) {
    auto v = std::make_shared<const std::vector<T>>(std::move(own));
    data_ = v->data();
    size_ = v->size();
    keep_ = std::move(v);
  }
  ResidentArray(const T* data, std::size_t size, std::shared_ptr<const void> keep)
      : data_(data), size_(size), keep_(std::move(keep)) {}
  const T* data() const { return data_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T& operator[](std::size_t i) const {
    assert(i < size_);
    return data_[i];
  }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

 private:
  const T* data_ = nullptr;
  std::size_t size_ = 0;
  std::shared_ptr<const void> keep_;
};

struct ResidentComplex {
  ResidentArray<hs_float4> position;        // R^4, per vertex
  ResidentArray<hs_float4> vertex_normal4;  // unit, per vertex (the paper's hue mode)
  ResidentArray<hs_int4> tets;              // vertex ids, per tetrahedron
  ResidentArray<hs_uint> glue;              // packed gluing words, four per tetrahedron
  ResidentArray<hs_uchar> owner_mask;       // bit e: this tetrahedron owns its local edge e
  std::vector<hs_float4> block_box;       // lo, hi of each scan block's vertices (culling)
  ResidentArray<hs_float4> sub_box;       // the same per HS_SUB_BLOCK tetrahedra (classification)
  bool non_orientable = false;            // some gluing is even (validate: then not orientable)
  bool exact_normals = false;             // vertex_normal4 are the immersion's exact normals

  std::uint32_t num_vertices() const { return static_cast<std::uint32_t>(position.size()); }
  std::uint32_t num_tets() const { return static_cast<std::uint32_t>(tets.size()); }
};

// Flattens a complex for the engine: its own copies of the arrays in the device form, the
// owner masks found by walking every edge ring with tnext once (complex/device_form.h), then
// as make_resident(file). Throws as that does, and
// std::length_error beyond 2^27 tetrahedra. Complexes with boundary are fine: the rings of
// boundary edges are paths, walked end to end (kernels/common/ring.h).
ResidentComplex make_resident(const TetComplex& c, hs_uint block);

// A loaded file's arrays as the resident complex, viewed where they lie (nothing copied);
// the engine's guard check_device_structure (complex/validate.h) runs first, whatever the
// file's validation, so that every walk stays on tetrahedra that hold its edge. The owner
// masks come from the file: they decide which tetrahedron emits a surface vertex, never where
// memory is read or written, so a wrong mask in a file that was never validated can give a
// wrong section but not an unsafe one (the engine refuses a triangle without its vertices).
// Builds the culling boxes of `block` tetrahedra (and of sub-blocks). Throws
// std::invalid_argument for a complex that fails the guard (naming the first problem) or has
// no vertex 4-normals.
ResidentComplex make_resident(const ComplexFile& f, hs_uint block);

// Arrays in the device form, owned: what make_resident(DeviceForm) takes over.
struct DeviceForm {
  std::vector<hs_float4> position, vertex_normal4;
  std::vector<hs_int4> tets;
  std::vector<hs_uint> glue;
  bool exact_normals = false;
};
// The resident complex of arrays built elsewhere in the device form (a rank's share,
// cluster/share.h), moved in as they are: the guard, the owner masks from the rings and the
// culling boxes as make_resident(file) makes them. Throws as that does.
ResidentComplex make_resident(DeviceForm&& d, hs_uint block);

// The vertex star: the tetrahedra around each vertex, as corners 4t + label (the label of the
// vertex in t), those of vertex v at corner[begin[v] .. begin[v + 1]) in increasing order. The
// lower links of the timeline walk it (kernels/common/lower_link.h); 4 bytes per corner, so 16
// per tetrahedron, built by a counting sort on the first query and then kept resident.
struct VertexStar {
  std::vector<hs_uint> begin;   // V + 1
  std::vector<hs_uint> corner;  // 4 T
  hs_uint max_link = 0;         // a bound on any link's vertex count: the largest star + 2
};
VertexStar make_vertex_star(const ResidentArray<hs_int4>& tets, hs_uint num_vertices);

// Bytes the engine keeps resident per tetrahedron, vertices included: tet_vertices (int4),
// packed gluings (uint4), the owner mask (one byte) and the sub-block boxes (two float4 per
// HS_SUB_BLOCK tetrahedra) per tetrahedron, position and normal4 (float4 each) per vertex.
// Loaded from a file, all but the boxes are the file's own bytes.
double device_bytes_per_tet(const TetComplex& c);
double device_bytes_per_tet(std::int64_t vertices, std::int64_t tets);

// The bytes a slice works in beside the resident complex: its cases (1 per tetrahedron),
// slots (4), cut masks and culling (about 1), side values (4 per vertex) and heights (4 per
// vertex, once a normal repeats). With the file's bytes (held once: make_resident(file)) and
// the section, what a slice holds at its peak; PoCL adds its runtime (about 77 MB here) when
// the OpenCL path starts.
double slice_working_bytes(std::int64_t vertices, std::int64_t tets);

}  // namespace hs
