// The OpenCL path: the Connection Machine emulated. The complex is uploaded once; each slice
// runs the program of kernels/slice.cl over its virtual-processor sets, each kernel launched
// through its generated typed signature (engine/vp.h, VpKernel):
//   vertices:   s = n.x - d  (or the normal's heights, kept for a run of slices with one normal)
//   blocks:     classify and count, scan, compact  (enumerate the active set in tetrahedron order)
//   active:     polygons, triangles
//   surface vertices, four at a time: route (messages around edges by tnext)
#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "cl/runtime.h"
#include "common/slice.h"
#include "engine/engine.h"
#include "engine/engine_internal.h"
#include "engine/kernel_abi.h"
#include "engine/resident.h"
#include "engine/vp.h"
#include "common/critical.h"
#include "kernels/critical_signatures.h"
#include "kernels/double_points_signatures.h"
#include "kernels/slice_signatures.h"

namespace hs {

namespace {

class OpenClEngine final : public Engine {
 public:
  OpenClEngine(const TetComplex& c, const EngineOptions& o, const ResidentComplex& r,
               std::shared_ptr<LiveBlocks> blocks)
      : rt_(o.device, o.profile),
        profile_(o.profile),
        zero_copy_(o.zero_copy && rt_.device().getInfo<CL_DEVICE_TYPE>() == CL_DEVICE_TYPE_CPU),
        link_capacity_(std::clamp(o.link_capacity, 1, HS_LINK_CAPACITY)) {
    V_ = r.num_vertices();
    folded_hue_ = r.non_orientable;
    hue_bits_ = hue_bits(c, o.hue, r.non_orientable);
    T_ = r.num_tets();
    nblocks_ = scan_blocks(T_);
    const cl::Context& ctx = rt_.context();
    pos_.upload(ctx, r.position.data(), r.position.size());
    vn4_.upload(ctx, r.vertex_normal4.data(), r.vertex_normal4.size());
    tets_.upload(ctx, r.tets.data(), r.tets.size());
    glue_.upload(ctx, r.glue.data(), r.glue.size());
    owner_.upload(ctx, r.owner_mask.data(), r.owner_mask.size());
    edge_base_.upload(ctx, r.edge_base.data(), r.edge_base.size());
    ring_begin_.upload(ctx, r.ring_begin.data(), r.ring_begin.size());
    ring_member_.upload(ctx, r.ring_member.data(), r.ring_member.size());
    sub_box_.upload(ctx, r.sub_box.data(), r.sub_box.size());
    blocks_ = blocks ? std::move(blocks) : std::make_shared<LiveBlocks>(r.block_box);
    live_list_.reserve(ctx, nblocks_ + 1);
    cases_.reserve(ctx, T_);
    cut_mask_.reserve(ctx, sub_blocks(T_));
    s_.reserve(ctx, V_);
    height_.reserve(ctx, V_);
    sub_range_.reserve(ctx, 2 * static_cast<std::size_t>(sub_blocks(T_)));
    slot_of_.reserve(ctx, T_);
    sums_.reserve(ctx, nblocks_ + 1);
    reserve_active(std::max<std::size_t>(1024, T_ / 8), std::max<std::size_t>(1024, T_ / 8));
    program_ = rt_.build(kernels::slice::source, "kernels/slice.cl", "-cl-std=CL1.2");
    vertex_side_ = decltype(vertex_side_)(program_);
    height_range_ = decltype(height_range_)(program_);
    classify_count_ = decltype(classify_count_)(program_);
    block_scan_ = decltype(block_scan_)(program_);
    compact_ = decltype(compact_)(program_);
    polygons_ = decltype(polygons_)(program_);
    route_ = decltype(route_)(program_);
    finish_ = decltype(finish_)(program_);
    triangles_ = decltype(triangles_)(program_);
  }

  void slice(const Hyperplane& h, Surface& out) override {
    try {
      run_slice(h, out);
    } catch (const cl::Error& e) {
      throw std::runtime_error(std::string("OpenCL error in ") + e.what() + " (code " + std::to_string(e.err()) +
                               ") while slicing on " + rt_.description());
    }
  }

  void vertex_links(const Hyperplane& h, std::vector<std::uint32_t>& code, std::vector<float>& height) override {
    try {
      run_vertex_links(h, code, height);
    } catch (const cl::Error& e) {
      throw std::runtime_error(std::string("OpenCL error in ") + e.what() + " (code " + std::to_string(e.err()) +
                               ") while reading vertex links on " + rt_.description());
    }
  }

  std::string backend() const override { return "opencl"; }
  std::string device() const override { return rt_.description(); }
  unsigned parallelism() const override {
    return std::max<cl_uint>(1, rt_.device().getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>());
  }

 private:
  void run_slice(const Hyperplane& h, Surface& out) {
    cl::CommandQueue& q = rt_.queue();
    const hs_plane H = to_plane(h);
    const VpSet one{1, 1};
    stages_.clear();
    events_.clear();

    // Culling on the host (the front end, as on the Connection Machine): the live blocks go to
    // the device with the slice's other parameters, so no read-back is needed to size the
    // classification.
    const std::vector<hs_uint>& live = blocks_->find(H);
    const auto L = static_cast<hs_uint>(live.size());
    if (L > 0) q.enqueueWriteBuffer(live_list_.buffer(), CL_FALSE, 0, sizeof(hs_uint) * L, live.data());
    const VpSet live_blocks{L, 64};
    // A run of slices with one normal (the interval index is built for it) keeps the normal's
    // heights n.x: no pass over every vertex, and the side values by a subtraction.
    const SidePlan sides = plan_sides(blocks_->used_index(), std::size_t(L) * kScanBlock, V_);
    if (sides.heights && !kept_.hold(H.n)) {
      hs_plane H0 = H;
      H0.d = 0.0f;
      run(vertex_side_.bind(V_, pos_, H0, height_), VpSet{V_}, "heights");
      run(height_range_.bind(sub_blocks(T_), T_, tets_, height_, sub_range_), VpSet{sub_blocks(T_)}, "heights");
      kept_ = {H.n, true};
    }
    if (sides.vertex_pass) run(vertex_side_.bind(V_, pos_, H, s_), VpSet{V_}, "vertex_side");
    run(classify_count_.bind(T_, L, live_list_, sub_box_, sub_range_, sides.heights ? 1u : 0u, H,
                             sides.at_positions ? 1u : 0u, tets_,
                             sides.heights ? height_ : s_, sides.heights ? H.d : 0.0f, pos_, owner_, cases_, cut_mask_,
                             sums_),
        live_blocks, "classify_count");
    // Enumerate: scan the live blocks' counts, then read the totals (16 bytes) to size the outputs.
    run(block_scan_.bind(L, sums_), one, "block_scan");
    hs_uint4 total;
    q.enqueueReadBuffer(sums_.buffer(), CL_TRUE, sizeof(hs_uint4) * L, sizeof(hs_uint4), &total);
    const hs_uint A = total.y, tris = total.x, verts = total.z;
    traffic_ = {blocks_->examined(), std::min<std::size_t>(std::size_t(L) * kScanBlock, T_), total.w, A, verts, tris,
                V_, T_, sides.vertex_pass};
    reserve_active(A, verts);
    out.active_tets.resize(A);
    out.position.resize(verts);
    out.normal.resize(verts);
    out.rgba.resize(verts);
    out.triangles.resize(3 * static_cast<std::size_t>(tris));
    out.triangle_tet.resize(tris);
    if (zero_copy_) {
      // The kernels write the surface where the caller reads it (the read-back of 5.5 MB was
      // 0.3 ms of a plate-4 slice at 800k).
      const cl::Context& ctx = rt_.context();
      active_tets_.wrap(ctx, out.active_tets.data(), A);
      out_pos_.wrap(ctx, out.position.data(), verts);
      out_normal_.wrap(ctx, out.normal.data(), verts);
      out_rgba_.wrap(ctx, out.rgba.data(), verts);
      out_tri_.wrap(ctx, out.triangles.data(), out.triangles.size());
      out_tri_tet_.wrap(ctx, out.triangle_tet.data(), tris);
    } else {
      out_tri_.reserve(rt_.context(), 3 * static_cast<std::size_t>(tris));
      out_tri_tet_.reserve(rt_.context(), tris);
    }

    run(compact_.bind(T_, kScanBlock, L, live_list_, cut_mask_, cases_, owner_, sums_, active_, active_tets_,
                      slot_of_),
        live_blocks, "compact");
    const VpSet active{A};
    if (A > 0) {
      const hs_uint hue = hue_bits_;
      run(polygons_.bind(A, active_, tets_, pos_, height_, sides.heights ? 1u : 0u, vn4_, H, hue, edge_base_,
                         ring_begin_, polygon_normal_, normal4_, vertex_owner_, vertex_ring_, out_pos_, out_normal_,
                         shade_aux_),
          active, "polygons");
      run(route_.bind(verts, A, vertex_owner_, vertex_ring_, ring_member_, slot_of_, polygon_normal_, normal4_, H.n,
                      hue, edge_vertex_, vertex_sum_),
          VpSet{(verts + HS_ROUTE_LANES - 1) / HS_ROUTE_LANES, 64}, "route");
      run(finish_.bind(verts, hue, vertex_sum_, shade_aux_, out_normal_, out_rgba_), VpSet{verts}, "finish");
      run(triangles_.bind(A, H.flip, active_, edge_vertex_, out_tri_, out_tri_tet_), active, "triangles");
    }
    deliver(active_tets_.buffer(), out.active_tets);
    deliver(out_pos_.buffer(), out.position);
    deliver(out_normal_.buffer(), out.normal);
    deliver(out_rgba_.buffer(), out.rgba);
    deliver(out_tri_.buffer(), out.triangles);
    deliver(out_tri_tet_.buffer(), out.triangle_tet);
    q.finish();
    for (auto& [name, ev] : events_)
      stages_.push_back({name, 1e-6 * double(ev.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                                              ev.getProfilingInfo<CL_PROFILING_COMMAND_START>())});
  }

  void run_vertex_links(const Hyperplane& h, std::vector<std::uint32_t>& code, std::vector<float>& height) {
    cl::CommandQueue& q = rt_.queue();
    stages_.clear();
    events_.clear();
    if (star_begin_.capacity() == 0) {
      // The star is built once, on the host from the resident tetrahedra, then kept on the
      // device; so is the program (slicing alone never pays for either).
      std::vector<hs_int4> tets(T_);
      if (T_ > 0) q.enqueueReadBuffer(tets_.buffer(), CL_TRUE, 0, sizeof(hs_int4) * T_, tets.data());
      star_ = make_vertex_star(tets, V_);
      star_begin_.upload(rt_.context(), star_.begin.data(), star_.begin.size());
      star_corner_.upload(rt_.context(), star_.corner.data(), star_.corner.size());
      star_.corner = {};  // the device holds it; the host keeps begin and max_link
      critical_ = rt_.build(kernels::critical::source, "kernels/critical.cl", "-cl-std=CL1.2");
      vertex_link_ = decltype(vertex_link_)(critical_);
      heights_.reserve(rt_.context(), V_);
      codes_.reserve(rt_.context(), V_);
    }
    hs_plane H = to_plane(h);
    H.d = 0.0f;
    const VpSet vertices{V_};
    run(vertex_side_.bind(V_, pos_, H, heights_), vertices, "heights");
    run(vertex_link_.bind(V_, link_capacity_, star_begin_, star_corner_, tets_, glue_, heights_, codes_), vertices,
        "vertex_link");
    code.resize(V_);
    height.resize(V_);
    read(heights_.buffer(), height);
    read(codes_.buffer(), code);
    q.finish();
    for (auto& [name, ev] : events_)
      stages_.push_back({name, 1e-6 * double(ev.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                                              ev.getProfilingInfo<CL_PROFILING_COMMAND_START>())});
    std::vector<hs_uint> large;
    for (hs_uint v = 0; v < V_; ++v)
      if (code[v] & HS_LINK_OVERFLOW) large.push_back(v);
    if (large.empty()) return;
    // Links beyond a work-item's scratch: the same steps on the host, over the star read back.
    std::vector<hs_int4> tets(T_);
    std::vector<hs_uint> glue(4 * static_cast<std::size_t>(T_));
    q.enqueueReadBuffer(tets_.buffer(), CL_TRUE, 0, sizeof(hs_int4) * T_, tets.data());
    q.enqueueReadBuffer(glue_.buffer(), CL_TRUE, 0, sizeof(hs_uint) * glue.size(), glue.data());
    star_.corner.resize(4 * static_cast<std::size_t>(T_));
    q.enqueueReadBuffer(star_corner_.buffer(), CL_TRUE, 0, sizeof(hs_uint) * star_.corner.size(), star_.corner.data());
    std::vector<hs_uint> fixed(large.size());
    host_vertex_links(star_, tets.data(), glue.data(), height.data(), large.data(), large.size(), fixed.data());
    star_.corner = {};
    for (std::size_t k = 0; k < large.size(); ++k) code[large[k]] = fixed[k];
  }

  void double_pairs(DoublePairs& out) override {
    try {
      run_double_pairs(out);
    } catch (const cl::Error& e) {
      throw std::runtime_error(std::string("OpenCL error in ") + e.what() + " (code " + std::to_string(e.err()) +
                               ") while looking for double points on " + rt_.description());
    }
  }

  // The tree is built on the host from the resident arrays read back (the positions jittered)
  // and uploaded; one work-item per leaf walks it and tests its tetrahedra's candidates on the
  // spot, keeping up to kHitRoom hits (the host walks again for a leaf with more); one
  // work-item per hit then computes its polygon in full.
  void run_double_pairs(DoublePairs& out) {
    using clock = std::chrono::steady_clock;
    constexpr hs_uint kHitRoom = 8;
    cl::CommandQueue& q = rt_.queue();
    const cl::Context& ctx = rt_.context();
    stages_.clear();
    events_.clear();
    const auto t0 = clock::now();
    std::vector<hs_int4> tets(T_);
    std::vector<hs_float4> resident_pos(V_);
    if (T_ > 0) q.enqueueReadBuffer(tets_.buffer(), CL_TRUE, 0, sizeof(hs_int4) * T_, tets.data());
    if (V_ > 0) q.enqueueReadBuffer(pos_.buffer(), CL_TRUE, 0, sizeof(hs_float4) * V_, resident_pos.data());
    const std::vector<hs_float4> pos = jittered_positions(resident_pos, tets);
    const DoublePointIndex index = make_double_point_index(pos, tets);
    const auto t1 = clock::now();
    out.tets = T_;
    out.index_bytes = index.bytes();
    out.index_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    out.candidates = 0;
    out.polygons.clear();
    if (T_ == 0) return;
    if (dp_program_() == nullptr) {
      dp_program_ = rt_.build(kernels::double_points::source, "kernels/double_points.cl", "-cl-std=CL1.2");
      dp_search_ = decltype(dp_search_)(dp_program_);
      dp_polygon_ = decltype(dp_polygon_)(dp_program_);
    }
    Pvar<hs_float4> box, node_box, jittered;
    jittered.upload(ctx, pos.data(), pos.size());
    const hs_uint L = double_point_leaves(T_);
    Pvar<hs_uint> candidates, found;
    Pvar<hs_int> room_a, room_b;
    box.upload(ctx, index.box.data(), index.box.size());
    node_box.upload(ctx, index.node_box.data(), index.node_box.size());
    candidates.reserve(ctx, L);
    found.reserve(ctx, L);
    room_a.reserve(ctx, std::size_t{kHitRoom} * L);
    room_b.reserve(ctx, std::size_t{kHitRoom} * L);
    run(dp_search_.bind(T_, L, tets_, jittered, box, node_box, index.tree, kHitRoom, candidates, found, room_a, room_b),
        VpSet{L, 64}, "dp_search");
    std::vector<hs_uint> cand(L), nfound(L);
    std::vector<hs_int> ra(std::size_t{kHitRoom} * L), rb(std::size_t{kHitRoom} * L);
    q.enqueueReadBuffer(candidates.buffer(), CL_FALSE, 0, sizeof(hs_uint) * L, cand.data());
    q.enqueueReadBuffer(found.buffer(), CL_FALSE, 0, sizeof(hs_uint) * L, nfound.data());
    q.enqueueReadBuffer(room_a.buffer(), CL_FALSE, 0, sizeof(hs_int) * ra.size(), ra.data());
    q.enqueueReadBuffer(room_b.buffer(), CL_TRUE, 0, sizeof(hs_int) * rb.size(), rb.data());
    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
    for (hs_uint j = 0; j < L; ++j) {
      out.candidates += cand[j];
      if (nfound[j] <= kHitRoom) {
        for (hs_uint k = 0; k < nfound[j]; ++k) pairs.emplace_back(ra[kHitRoom * j + k], rb[kHitRoom * j + k]);
        continue;
      }
      search_double_pairs_of_leaf(j, index, pos, tets, pairs);
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<hs_int> ha, hb;
    for (const auto& [a, b] : pairs) ha.push_back(a), hb.push_back(b);
    const auto H = static_cast<hs_uint>(ha.size());
    if (H > 0) {
      Pvar<hs_int> hit_a, hit_b;
      hit_a.upload(ctx, ha.data(), H);
      hit_b.upload(ctx, hb.data(), H);
      Pvar<hs_uchar> hn;
      Pvar<hs_float4> xs;
      Pvar<hs_int> keys;
      hn.reserve(ctx, H);
      xs.reserve(ctx, std::size_t{HS_DP_MAX_VERTICES} * H);
      keys.reserve(ctx, std::size_t{HS_DP_MAX_VERTICES} * HS_DP_KEY_WORDS * H);
      run(dp_polygon_.bind(H, hit_a, hit_b, tets_, jittered, hn, xs, keys), VpSet{H}, "dp_polygon");
      std::vector<hs_uchar> nh(H);
      std::vector<hs_float4> x(std::size_t{HS_DP_MAX_VERTICES} * H);
      std::vector<hs_int> k(std::size_t{HS_DP_MAX_VERTICES} * HS_DP_KEY_WORDS * H);
      q.enqueueReadBuffer(hn.buffer(), CL_FALSE, 0, H, nh.data());
      q.enqueueReadBuffer(xs.buffer(), CL_FALSE, 0, sizeof(hs_float4) * x.size(), x.data());
      q.enqueueReadBuffer(keys.buffer(), CL_TRUE, 0, sizeof(hs_int) * k.size(), k.data());
      out.polygons.resize(H);
      for (hs_uint i = 0; i < H; ++i) {
        DoublePolygon& p = out.polygons[i];
        p.a = ha[i];
        p.b = hb[i];
        for (hs_uint j = 0; j < nh[i]; ++j) {
          const std::size_t at = std::size_t{HS_DP_MAX_VERTICES} * i + j;
          p.x.push_back(x[at]);
          std::array<std::int32_t, HS_DP_KEY_WORDS> key{};
          for (int w = 0; w < HS_DP_KEY_WORDS; ++w) key[w] = k[at * HS_DP_KEY_WORDS + w];
          p.key.push_back(key);
        }
      }
    }
    q.finish();
    out.search_ms = std::chrono::duration<double, std::milli>(clock::now() - t1).count();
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
  // The slice's result in b to the host vector v: read back, or with zero copy (b wraps v)
  // mapped, so that the host sees what the kernels wrote there, and unmapped again.
  template <class T>
  void deliver(const cl::Buffer& b, std::vector<T>& v) {
    if (!zero_copy_) return read(b, v);
    if (v.empty()) return;
    cl::Event* ev = nullptr;
    if (profile_) ev = &events_.emplace_back("readback", cl::Event()).second;
    void* p = rt_.queue().enqueueMapBuffer(b, CL_FALSE, CL_MAP_READ, 0, v.size() * sizeof(T), nullptr, ev);
    rt_.queue().enqueueUnmapMemObject(b, p);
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
    if (!zero_copy_) active_tets_.reserve(ctx, active);
    polygon_normal_.reserve(ctx, active);
    // Written and read only where the hue is routed; a placeholder otherwise.
    normal4_.reserve(ctx, (hue_bits_ & HS_HUE_MODE_MASK) == HS_HUE_ROUTED ? active : 1);
    edge_vertex_.reserve(ctx, 6 * active);
    if (!zero_copy_) {
      out_pos_.reserve(ctx, verts);
      out_normal_.reserve(ctx, verts);
      out_rgba_.reserve(ctx, verts);
    }
    shade_aux_.reserve(ctx, (hue_bits_ & HS_SHADE_EXACT) ? verts : 1);
    vertex_owner_.reserve(ctx, verts);
    vertex_ring_.reserve(ctx, verts);
    vertex_sum_.reserve(ctx, verts);
  }

  ClRuntime rt_;
  hs_uint hue_bits_ = 0;
  bool profile_;
  bool zero_copy_;  // EngineOptions::zero_copy on a CPU device
  std::vector<std::pair<std::string, cl::Event>> events_;
  hs_uint V_ = 0, T_ = 0, nblocks_ = 0;
  cl::Program program_;
  VpKernel<kernels::slice::vertex_side> vertex_side_;
  VpKernel<kernels::slice::height_range> height_range_;
  VpKernel<kernels::slice::classify_count> classify_count_;
  VpKernel<kernels::slice::block_scan> block_scan_;
  VpKernel<kernels::slice::compact> compact_;
  VpKernel<kernels::slice::polygons> polygons_;
  VpKernel<kernels::slice::route> route_;
  VpKernel<kernels::slice::finish> finish_;
  VpKernel<kernels::slice::triangles> triangles_;
  // Critical points: the program, the vertex star and the per-query variables.
  int link_capacity_;
  cl::Program critical_;
  VpKernel<kernels::critical::vertex_link> vertex_link_;
  VertexStar star_;
  // Double points: the program, built on the first query.
  cl::Program dp_program_;
  VpKernel<kernels::double_points::dp_search> dp_search_;
  VpKernel<kernels::double_points::dp_polygon> dp_polygon_;
  Pvar<hs_uint> star_begin_, star_corner_, codes_;
  Pvar<float> heights_;
  // The resident complex.
  Pvar<hs_float4> pos_, vn4_, sub_box_;
  Pvar<hs_int4> tets_;
  Pvar<hs_uint> glue_, edge_base_, ring_begin_, ring_member_;
  Pvar<hs_uchar> owner_;
  std::shared_ptr<LiveBlocks> blocks_;  // culling runs on the host
  // Per-slice parallel variables over vertices, tetrahedra, blocks and active tetrahedra.
  // Side values; the heights n.x of normal kept_.n and each sub-block's range of them.
  Pvar<float> s_, height_, sub_range_;
  KeptHeights kept_;
  Pvar<hs_uchar> cases_;
  Pvar<hs_uint> cut_mask_;
  Pvar<hs_int> slot_of_, active_tets_, edge_vertex_;
  Pvar<hs_uint4> sums_;
  Pvar<hs_uint> live_list_, vertex_owner_, vertex_ring_;
  Pvar<hs_active> active_;
  Pvar<hs_float4> polygon_normal_, normal4_, shade_aux_, vertex_sum_;
  // The surface.
  Pvar<hs_float4> out_pos_, out_normal_;
  Pvar<hs_uint> out_rgba_, out_tri_;
  Pvar<hs_int> out_tri_tet_;
};

}  // namespace

std::unique_ptr<Engine> make_opencl_engine(const TetComplex& c, const EngineOptions& o, const ResidentComplex& r,
                                           std::shared_ptr<LiveBlocks> blocks) {
  try {
    return std::make_unique<OpenClEngine>(c, o, r, std::move(blocks));
  } catch (const cl::Error& e) {
    throw std::runtime_error(std::string("OpenCL error in ") + e.what() + " (code " + std::to_string(e.err()) + ")");
  }
}

std::vector<std::string> list_opencl_devices() {
  std::vector<std::string> out;
  const auto all = enumerate_cl_devices();
  for (std::size_t i = 0; i < all.size(); ++i) out.push_back(std::to_string(i) + ": " + all[i].description);
  return out;
}

}  // namespace hs
