// The OpenCL path: the Connection Machine emulated. The complex is uploaded once; each slice
// runs the program of kernels/slice.cl over its virtual-processor sets:
//   vertices:   s = n.x - d
//   tetrahedra: classify
//   blocks:     count, scan, compact  (enumerate the active set in tetrahedron order)
//   active:     polygons, route (messages around edges by tnext), triangles
#include <algorithm>
#include <memory>
#include <stdexcept>

#include "cl/runtime.h"
#include "common/slice.h"
#include "engine.h"
#include "engine_internal.h"
#include "resident.h"
#include "vp.h"

extern const char* const hs_kernel_source_slice;

namespace hs {

namespace {

cl_float4 f4(const glm::vec4& v) { return cl_float4{{v.x, v.y, v.z, v.w}}; }

class OpenClEngine final : public Engine {
 public:
  OpenClEngine(const TetComplex& c, const EngineOptions& o) : rt_(o.device, o.profile), hue_(o.hue), profile_(o.profile) {
    const ResidentComplex r = make_resident(c, kScanBlock);
    V_ = r.num_vertices();
    T_ = r.num_tets();
    nblocks_ = scan_blocks(T_);
    const cl::Context& ctx = rt_.context();
    pos_.upload(ctx, r.position.data(), r.position.size());
    vn4_.upload(ctx, r.vertex_normal4.data(), r.vertex_normal4.size());
    tets_.upload(ctx, r.tets.data(), r.tets.size());
    glue_.upload(ctx, r.glue.data(), r.glue.size());
    owner_.upload(ctx, r.owner_mask.data(), r.owner_mask.size());
    block_box_ = r.block_box;
    live_.resize(nblocks_);
    live_host_.resize(nblocks_ + 1);
    live_list_.reserve(ctx, nblocks_ + 1);
    s_.reserve(ctx, V_);
    cases_.reserve(ctx, T_);
    slot_of_.reserve(ctx, T_);
    sums_.reserve(ctx, nblocks_ + 1);
    reserve_active(std::max<std::size_t>(1024, T_ / 8), std::max<std::size_t>(1024, T_ / 8));
    program_ = rt_.build(hs_kernel_source_slice, "kernels/slice.cl", "-cl-std=CL1.2");
    vertex_side_ = cl::Kernel(program_, "vertex_side");
    classify_ = cl::Kernel(program_, "classify");
    block_count_ = cl::Kernel(program_, "block_count");
    block_scan_ = cl::Kernel(program_, "block_scan");
    compact_ = cl::Kernel(program_, "compact");
    polygons_ = cl::Kernel(program_, "polygons");
    route_ = cl::Kernel(program_, "route");
    triangles_ = cl::Kernel(program_, "triangles");
  }

  void slice(const Hyperplane& h, Surface& out) override {
    try {
      run_slice(h, out);
    } catch (const cl::Error& e) {
      throw std::runtime_error(std::string("OpenCL error in ") + e.what() + " (code " + std::to_string(e.err()) +
                               ") while slicing on " + rt_.description());
    }
  }

  std::string backend() const override { return "opencl"; }
  std::string device() const override { return rt_.description(); }

 private:
  void run_slice(const Hyperplane& h, Surface& out) {
    cl::CommandQueue& q = rt_.queue();
    const cl_float4 n = f4(h.normal), e1 = f4(h.e1), e2 = f4(h.e2), e3 = f4(h.e3);
    const cl_float d = h.offset;
    const cl_uint flip = to_plane(h).flip;
    const VpSet vertices{V_}, one{1, 1};
    stages_.clear();
    events_.clear();

    vertex_side_.setArg(0, V_), vertex_side_.setArg(1, pos_.buffer()), vertex_side_.setArg(2, n);
    vertex_side_.setArg(3, d), vertex_side_.setArg(4, s_.buffer());
    run(vertex_side_, vertices, "vertex_side");
    // Culling on the host (the front end, as on the Connection Machine): the live blocks go to
    // the device with the slice's other parameters, so no read-back is needed to size the
    // classification.
    const hs_plane H = to_plane(h);
    for (hs_uint b = 0; b < nblocks_; ++b)
      live_[b] = static_cast<hs_uchar>(hs_block_straddles(block_box_[2 * b], block_box_[2 * b + 1], H.n, H.d));
    hs_list_live(nblocks_, live_.data(), live_host_.data());
    const hs_uint L = live_host_[nblocks_];
    if (L > 0) q.enqueueWriteBuffer(live_list_.buffer(), CL_FALSE, 0, sizeof(hs_uint) * L, live_host_.data());
    const VpSet live_tets{static_cast<std::size_t>(L) * kScanBlock, kScanBlock}, live_blocks{L, 64};
    classify_.setArg(0, T_), classify_.setArg(1, L), classify_.setArg(2, live_list_.buffer());
    classify_.setArg(3, tets_.buffer()), classify_.setArg(4, s_.buffer()), classify_.setArg(5, cases_.buffer());
    run(classify_, live_tets, "classify");
    // Enumerate: count per live block, scan, then read the totals (16 bytes) to size the outputs.
    block_count_.setArg(0, T_), block_count_.setArg(1, kScanBlock), block_count_.setArg(2, L);
    block_count_.setArg(3, live_list_.buffer()), block_count_.setArg(4, cases_.buffer());
    block_count_.setArg(5, owner_.buffer()), block_count_.setArg(6, sums_.buffer());
    run(block_count_, live_blocks, "block_count");
    block_scan_.setArg(0, L), block_scan_.setArg(1, sums_.buffer());
    run(block_scan_, one, "block_scan");
    hs_uint4 total;
    q.enqueueReadBuffer(sums_.buffer(), CL_TRUE, sizeof(hs_uint4) * L, sizeof(hs_uint4), &total);
    const hs_uint A = total.y, tris = total.x, verts = total.z;
    reserve_active(A, verts);
    out_tri_.reserve(rt_.context(), 3 * static_cast<std::size_t>(tris));
    out_tri_tet_.reserve(rt_.context(), tris);

    compact_.setArg(0, T_), compact_.setArg(1, kScanBlock), compact_.setArg(2, L);
    compact_.setArg(3, live_list_.buffer()), compact_.setArg(4, cases_.buffer()), compact_.setArg(5, owner_.buffer());
    compact_.setArg(6, sums_.buffer()), compact_.setArg(7, active_.buffer()), compact_.setArg(8, slot_of_.buffer());
    compact_.setArg(9, bases_.buffer());
    run(compact_, live_blocks, "compact");
    const VpSet active{A};
    if (A > 0) {
      int k = 0;
      for (const cl::Buffer* b : {&active_.buffer(), &tets_.buffer(), &pos_.buffer(), &s_.buffer(), &cases_.buffer()})
        polygons_.setArg(1 + k++, *b);
      polygons_.setArg(0, A), polygons_.setArg(6, n), polygons_.setArg(7, e1), polygons_.setArg(8, e2);
      polygons_.setArg(9, e3), polygons_.setArg(10, d), polygons_.setArg(11, flip);
      polygons_.setArg(12, normals_.buffer());
      run(polygons_, active, "polygons");
      k = 0;
      route_.setArg(k++, A);
      for (const cl::Buffer* b : {&active_.buffer(), &slot_of_.buffer(), &tets_.buffer(), &glue_.buffer(),
                                  &owner_.buffer(), &cases_.buffer(), &pos_.buffer(), &s_.buffer(), &vn4_.buffer()})
        route_.setArg(k++, *b);
      route_.setArg(k++, n), route_.setArg(k++, e1), route_.setArg(k++, e2), route_.setArg(k++, e3), route_.setArg(k++, d);
      route_.setArg(k++, static_cast<cl_uint>(hue_ == HueMode::Vertex ? HS_HUE_VERTEX : HS_HUE_ROUTED));
      for (const cl::Buffer* b : {&bases_.buffer(), &normals_.buffer(), &edge_vertex_.buffer(),
                                  &out_pos_.buffer(), &out_normal_.buffer(), &out_rgba_.buffer()})
        route_.setArg(k++, *b);
      run(route_, active, "route");
      triangles_.setArg(0, A), triangles_.setArg(1, flip), triangles_.setArg(2, active_.buffer());
      triangles_.setArg(3, cases_.buffer()), triangles_.setArg(4, bases_.buffer());
      triangles_.setArg(5, edge_vertex_.buffer()), triangles_.setArg(6, out_tri_.buffer());
      triangles_.setArg(7, out_tri_tet_.buffer());
      run(triangles_, active, "triangles");
    }
    out.active_tets.resize(A);
    out.position.resize(verts);
    out.normal.resize(verts);
    out.rgba.resize(verts);
    out.triangles.resize(3 * static_cast<std::size_t>(tris));
    out.triangle_tet.resize(tris);
    read(active_.buffer(), out.active_tets);
    read(out_pos_.buffer(), out.position);
    read(out_normal_.buffer(), out.normal);
    read(out_rgba_.buffer(), out.rgba);
    read(out_tri_.buffer(), out.triangles);
    read(out_tri_tet_.buffer(), out.triangle_tet);
    q.finish();
    for (auto& [name, ev] : events_)
      stages_.push_back({name, 1e-6 * double(ev.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                                              ev.getProfilingInfo<CL_PROFILING_COMMAND_START>())});
  }

  void run(cl::Kernel& k, const VpSet& set, const char* name) {
    if (set.count == 0) return;
    if (!profile_) {
      rt_.queue().enqueueNDRangeKernel(k, cl::NullRange, set.global_range(), set.local_range());
      return;
    }
    events_.emplace_back(name, cl::Event());
    rt_.queue().enqueueNDRangeKernel(k, cl::NullRange, set.global_range(), set.local_range(), nullptr,
                                     &events_.back().second);
  }
  template <class T>
  void read(const cl::Buffer& b, std::vector<T>& v) {
    if (v.empty()) return;
    if (!profile_) {
      rt_.queue().enqueueReadBuffer(b, CL_FALSE, 0, v.size() * sizeof(T), v.data());
      return;
    }
    events_.emplace_back("readback", cl::Event());
    rt_.queue().enqueueReadBuffer(b, CL_FALSE, 0, v.size() * sizeof(T), v.data(), nullptr, &events_.back().second);
  }
  void reserve_active(std::size_t active, std::size_t verts) {
    const cl::Context& ctx = rt_.context();
    active_.reserve(ctx, active);
    bases_.reserve(ctx, 2 * active);
    normals_.reserve(ctx, 2 * active);
    edge_vertex_.reserve(ctx, 6 * active);
    out_pos_.reserve(ctx, verts);
    out_normal_.reserve(ctx, verts);
    out_rgba_.reserve(ctx, verts);
  }

  ClRuntime rt_;
  HueMode hue_;
  bool profile_;
  std::vector<std::pair<std::string, cl::Event>> events_;
  hs_uint V_ = 0, T_ = 0, nblocks_ = 0;
  cl::Program program_;
  cl::Kernel vertex_side_, classify_, block_count_, block_scan_, compact_, polygons_, route_, triangles_;
  // The resident complex.
  Pvar<hs_float4> pos_, vn4_;
  Pvar<hs_int4> tets_;
  Pvar<hs_uint> glue_;
  Pvar<hs_uchar> owner_;
  std::vector<hs_float4> block_box_;  // host copy: culling runs on the host
  std::vector<hs_uchar> live_;
  std::vector<hs_uint> live_host_;
  // Per-slice parallel variables over vertices, tetrahedra, blocks and active tetrahedra.
  Pvar<float> s_;
  Pvar<hs_uchar> cases_;
  Pvar<hs_int> slot_of_, active_, edge_vertex_;
  Pvar<hs_uint4> sums_;
  Pvar<hs_uint> bases_, live_list_;
  Pvar<hs_float4> normals_;
  // The surface.
  Pvar<hs_float4> out_pos_, out_normal_;
  Pvar<hs_uint> out_rgba_, out_tri_;
  Pvar<hs_int> out_tri_tet_;
};

}  // namespace

std::unique_ptr<Engine> make_opencl_engine(const TetComplex& c, const EngineOptions& o) {
  try {
    return std::make_unique<OpenClEngine>(c, o);
  } catch (const cl::Error& e) {
    throw std::runtime_error(std::string("OpenCL error in ") + e.what() + " (code " + std::to_string(e.err()) + ")");
  }
}

std::unique_ptr<Engine> make_engine(const TetComplex& c, const EngineOptions& o) {
  if (o.backend == Backend::Serial) return make_serial_engine(c, o);
  return make_opencl_engine(c, o);
}

std::vector<std::string> list_opencl_devices() {
  std::vector<std::string> out;
  const auto all = enumerate_cl_devices();
  for (std::size_t i = 0; i < all.size(); ++i) out.push_back(std::to_string(i) + ": " + all[i].description);
  return out;
}

}  // namespace hs
