// The slicing engine: a complex made resident once, sliced by any number of hyperplanes.
//
// Two backends with one interface (OpenMM's Reference platform pattern): the OpenCL path (the
// Connection Machine emulated: one work-item per virtual processor) and the sequential path
// (the same kernels compiled as C++, one work-item after another). Both run one program per
// query, written once (engine/slice_program.h and its siblings), so they return the same
// triangles in the same order; positions agree to the bit where the device rounds like the
// host, normals and angles to a few ulps.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "complex/complex.h"
#include "complex/complex_file.h"
#include "engine/double_points.h"
#include "engine/hyperplane.h"
#include "engine/surface.h"

namespace hs {

struct ResidentComplex;  // engine/resident.h

// Auto: each slice on the path that is faster at its size (small sections sequential, large
// ones OpenCL; engine_auto.cpp), the sequential path alone without an OpenCL device. Both
// paths share one host-resident complex (on a CPU device the OpenCL buffers are views of it).
enum class Backend { OpenCL, Serial, Auto };
// Routed: the 4-normals of the tetrahedra around the edge; Vertex: the paper's (vertex
// 4-normals, angle interpolated); Auto (default): Vertex where the vertex 4-normals are the
// immersion's exact ones (the most accurate, measured against the analytic 3-torus), else
// Routed.
enum class HueMode { Auto, Routed, Vertex };

// PoCL's start-up on this machine: its runtime loaded and the programs built from a warm
// kernel cache, measured as the difference of one slice's whole command on the two paths of
// a small file (0.18 s against 0.05 s).
constexpr double kAutoOpenClAfterMs = 130.0;

struct EngineOptions {
  Backend backend = Backend::OpenCL;
  int device = -1;  // index into list_opencl_devices(); -1: PoCL's CPU device, else the first
  HueMode hue = HueMode::Auto;
  bool profile = false;  // record per-stage times (OpenCL events; adds a little overhead)
  // OpenCL on a CPU device: the kernels write the surface into the Surface's own vectors
  // (CL_MEM_USE_HOST_PTR), no read-back; false, or on any other device: device buffers, read
  // back after the slice. The results are the same (tests compare them).
  bool zero_copy = true;
  // Link vertices one OpenCL work-item holds (at most HS_LINK_CAPACITY, kernels/common/
  // critical.h); vertices with larger links are finished on the host. Tests lower it.
  int link_capacity = 128;
  // Told once when Backend::Auto finds no OpenCL device and runs on the sequential path alone
  // (the reason, one line); empty: the line goes to stderr.
  std::function<void(const std::string&)> notice = nullptr;
  // Backend::Auto starts its OpenCL path only when it pays: at the first whole-complex query,
  // or once the slices that it would have taken (kAutoSerialBelow) have spent this long on
  // the sequential path, PoCL's start-up as measured here (docs/DESIGN.md, "Virtual
  // processors"). A one-off slice of a large file thus never loads PoCL (0.13 s, 77 MB).
  // 0, or a device named (device >= 0): the OpenCL path from the start.
  double auto_opencl_after_ms = kAutoOpenClAfterMs;
  // Deliver Surface::vertex_owner with every slice (the router's own addresses: a distributed
  // rank keys its piece's vertices by them, cluster/share.h).
  bool vertex_owners = false;
};

// What the last slice touched, for the benchmark's floor (benchsuite): the tetrahedra of the
// live blocks, whether it ran the pass over every vertex, and the bytes it read by the model
// of slice_bytes_read.
struct SliceTraffic {
  // blocks: the block boxes the culling examined (all, or those the interval index names);
  // live_tets: the tetrahedra of the live blocks; classified: those of their straddling
  // sub-blocks, whose vertex ids and sides the classification read.
  std::size_t blocks = 0, live_tets = 0, classified = 0, active = 0, surface_vertices = 0, triangles = 0;
  std::size_t vertices = 0, tets = 0;  // of the complex
  bool vertex_pass = false;
};

// Bytes a slice reads and writes once each, by a model of its steps (docs/DESIGN.md,
// "Virtual processors"): block boxes (32 B per block); per live tetrahedron its share of the
// sub-block boxes and its case (2); per classified tetrahedron its vertex ids and owner bits
// (17); the positions of every vertex (16 each) and their side values (4) where the vertex pass
// ran, else of the classified tetrahedra's share of them; per active tetrahedron its record,
// slot and list entry, vertex ids, edge base, polygon normal and edge vertices (84); per
// surface vertex two 4-normals read (32), its position, normal, exact-normal direction and
// colour written (52), the router's sums written and read by the finishing (32), its ring
// bound (4) and its ring's members and their slots (8 each, counted as 5 members: 40); per
// triangle 16.
double slice_bytes_read(const SliceTraffic& t);

// Milliseconds of one slice's stages, in order (empty unless EngineOptions::profile).
struct StageTime {
  std::string name;
  double ms = 0.0;
};

class Engine {
 public:
  virtual ~Engine() = default;
  // Slices the resident complex by H into `out`, reusing its buffers. An empty surface (the
  // hyperplane misses the manifold) is not an error.
  virtual void slice(const Hyperplane& h, Surface& out) = 0;
  // "opencl" or "serial": the path (Backend::Auto: the path of the last slice).
  virtual std::string backend() const = 0;
  // The lower-link code of every vertex for the height h.normal . x (h.offset is ignored) and
  // the heights themselves, as the slicing steps compute them (kernels/common/lower_link.h; the
  // vertex star is built on the first call and kept resident). engine/critical.h decodes them.
  virtual void vertex_links(const Hyperplane& h, std::vector<std::uint32_t>& code, std::vector<float>& height) = 0;
  // The double points of the complex: every pair of tetrahedra that share no vertex and whose
  // images meet, with their polygon (engine/double_points.h), the tree of boxes built on the host and
  // dropped after the call. The same pairs, in the same order, with the same bits on both paths.
  virtual void double_pairs(DoublePairs& out) = 0;
  // True when the complex is non-orientable: orientation angles are then shown folded,
  // min(theta, pi - theta), in [0, pi/2] (docs/DESIGN.md, "Colours").
  bool folded_hue() const { return folded_hue_; }
  virtual std::string device() const = 0;
  // Per-stage times of the last slice (profile mode), else empty.
  virtual std::vector<StageTime> last_stages() const { return stages_; }
  // What the last slice touched.
  const SliceTraffic& last_traffic() const { return traffic_; }
  // Threads (compute units) the backend runs on: 1 for the sequential path.
  virtual unsigned parallelism() const = 0;

 protected:
  std::vector<StageTime> stages_;
  SliceTraffic traffic_;
  bool folded_hue_ = false;
};

// Uploads the complex. Throws NoOpenClDevice (cl/runtime.h) when OpenCL has no platform or
// device (the message says so and suggests --backend serial) on Backend::OpenCL;
// Backend::Auto then runs on the sequential path and says so. Throws std::runtime_error for a
// --device that does not exist or a program that does not build (on OpenCL and Auto alike),
// std::invalid_argument for a complex the engine cannot hold.
std::unique_ptr<Engine> make_engine(const TetComplex& c, const EngineOptions& options = {});
// The same over a loaded file's arrays, viewed where they lie (engine/resident.h): the complex
// is not copied.
std::unique_ptr<Engine> make_engine(const ComplexFile& f, const EngineOptions& options = {});
// The same over a resident complex already made (shared with whoever else holds it).
std::unique_ptr<Engine> make_engine(std::shared_ptr<const ResidentComplex> r, const EngineOptions& options = {});

// Stages with the same name (the several readbacks of one slice) summed into one, in order of
// first appearance.
std::vector<StageTime> merge_stages(const std::vector<StageTime>& stages);

// "index: platform / device (type)" for every OpenCL device, in the order --device counts.
std::vector<std::string> list_opencl_devices();

}  // namespace hs
