// The sequential path: the slicing steps of kernels/common/slice.h as plain loops on one
// thread, over the same arrays and in the same order as the OpenCL path. It is the baseline
// of every throughput figure and the reference of the parity tests.
#include <chrono>
#include <memory>

#include "common/slice.h"
#include "engine/engine.h"
#include "engine/engine_internal.h"
#include "engine/resident.h"

namespace hs {

namespace {

// A float4 array as the floats the vertex finishing reads (4 per vertex; glm::vec4 is 4 floats).
const float* floats(const std::vector<hs_float4>& v) { return reinterpret_cast<const float*>(v.data()); }

class SerialEngine final : public Engine {
 public:
  SerialEngine(const TetComplex& c, const EngineOptions& o, ResidentComplex r, std::shared_ptr<LiveBlocks> blocks)
      : r_(std::move(r)),
        blocks_(blocks ? std::move(blocks) : std::make_shared<LiveBlocks>(r_.block_box)),
        profile_(o.profile) {
    cases_.resize(r_.num_tets());
    cut_mask_.resize(sub_blocks(r_.num_tets()));
    s_.resize(r_.num_vertices());
    slot_of_.resize(r_.num_tets());
    sums_.resize(scan_blocks(r_.num_tets()) + 1);
    folded_hue_ = r_.non_orientable;
    hue_bits_ = hue_bits(c, o.hue, r_.non_orientable);
  }

  void slice(const Hyperplane& h, Surface& out) override {
    const hs_plane H = to_plane(h);
    const hs_uint T = r_.num_tets(), B = kScanBlock;
    stages_.clear();
    mark_ = std::chrono::steady_clock::now();
    const std::vector<hs_uint>& live_list = blocks_->find(H);
    const auto L = static_cast<hs_uint>(live_list.size());
    stage("cull_blocks");
    // A run of slices with one normal (the interval index is built for it) keeps the normal's
    // heights n.x: no pass over every vertex, and the side values by a subtraction.
    const SidePlan sides = plan_sides(blocks_->used_index(), std::size_t(L) * B, r_.num_vertices());
    if (sides.heights && !kept_.hold(H.n)) {
      height_.resize(r_.num_vertices());
      for (hs_uint v = 0; v < r_.num_vertices(); ++v) height_[v] = hs_vertex_side(r_.position[v], H.n, 0.0f);
      const hs_uint nsub = sub_blocks(T);
      sub_range_.resize(2 * static_cast<std::size_t>(nsub));
      for (hs_uint k = 0; k < nsub; ++k) hs_height_range(k, T, r_.tets.data(), height_.data(), sub_range_.data());
      kept_ = {H.n, true};
      stage("heights");
    }
    if (sides.vertex_pass) {
      for (hs_uint v = 0; v < r_.num_vertices(); ++v) s_[v] = hs_vertex_side(r_.position[v], H.n, H.d);
      stage("vertex_side");
    }
    for (hs_uint i = 0; i < L; ++i) {
      const hs_uint b = live_list[i];
      sums_[i] = hs_classify_block(b * B, std::min(T, (b + 1) * B), r_.sub_box.data(), sub_range_.data(),
                                   sides.heights ? 1u : 0u, H, sides.at_positions ? 1u : 0u,
                                   r_.tets.data(), sides.heights ? height_.data() : s_.data(),
                                   sides.heights ? H.d : 0.0f, r_.position.data(), r_.owner_mask.data(), cases_.data(),
                                   cut_mask_.data());
    }
    stage("classify_count");
    hs_scan_blocks(L, sums_.data());
    stage("block_scan");
    const hs_uint4 total = sums_[L];
    const hs_uint A = total.y;
    traffic_ = {blocks_->examined(), std::min<std::size_t>(std::size_t(L) * B, T), total.w, A, total.z, total.x,
                r_.num_vertices(), T, sides.vertex_pass};
    out.active_tets.resize(A);
    active_.resize(A);
    polygon_normal_.resize(A);
    if ((hue_bits_ & HS_HUE_MODE_MASK) == HS_HUE_ROUTED) normal4_.resize(A);
    edge_vertex_.resize(6 * static_cast<std::size_t>(A));
    out.position.resize(total.z);
    out.normal.resize(total.z);
    out.rgba.resize(total.z);
    if (hue_bits_ & HS_SHADE_EXACT) shade_aux_.resize(total.z);
    vertex_owner_.resize(total.z);
    vertex_ring_.resize(total.z);
    vertex_sum_.resize(total.z);
    out.triangles.resize(3 * static_cast<std::size_t>(total.x));
    out.triangle_tet.resize(total.x);
    for (hs_uint i = 0; i < L; ++i) {
      const hs_uint b = live_list[i];
      hs_compact_block(b * B, std::min(T, (b + 1) * B), sums_[i], cut_mask_.data(), cases_.data(), r_.owner_mask.data(),
                       active_.data(), out.active_tets.data(), slot_of_.data());
    }
    stage("compact");
    for (hs_uint i = 0; i < A; ++i) {
      hs_polygon_prefetch(i, A, active_.data(), r_.tets.data(), r_.edge_base.data(), r_.ring_begin.data(),
                          r_.position.data(), height_.data(), sides.heights ? 1u : 0u, r_.vertex_normal4.data(),
                          hs_reads_vertex_normal4(hue_bits_));
      hs_polygon(i, active_[i], r_.tets.data(), r_.position.data(), height_.data(), sides.heights ? 1u : 0u,
                 r_.vertex_normal4.data(), H, hue_bits_, r_.edge_base.data(), r_.ring_begin.data(),
                 polygon_normal_.data(), normal4_.data(), vertex_owner_.data(), vertex_ring_.data(),
                 out.position.data(), out.normal.data(), shade_aux_.data());
    }
    stage("polygons");
    for (hs_uint first = 0; first < total.z; first += HS_ROUTE_LANES)
      hs_route(first, std::min(total.z, first + HS_ROUTE_LANES), total.z, A, vertex_owner_.data(), vertex_ring_.data(),
               r_.ring_member.data(), slot_of_.data(), polygon_normal_.data(), normal4_.data(), H.n, hue_bits_,
               edge_vertex_.data(), vertex_sum_.data());
    stage("route");
    float* const normal = reinterpret_cast<float*>(out.normal.data());
    for (hs_uint v = 0; v < total.z; ++v)
      hs_finish_vertex(v, hue_bits_, floats(vertex_sum_), floats(shade_aux_), normal, out.rgba.data());
    stage("finish");
    for (hs_uint i = 0; i < A; ++i)
      hs_triangles(i, H.flip, active_.data(), edge_vertex_.data(), out.triangles.data(), out.triangle_tet.data());
    stage("triangles");
  }

  void vertex_links(const Hyperplane& h, std::vector<std::uint32_t>& code, std::vector<float>& height) override {
    const hs_uint V = r_.num_vertices();
    stages_.clear();
    mark_ = std::chrono::steady_clock::now();
    if (star_.begin.empty()) {
      star_ = make_vertex_star(r_.tets, V);
      stage("vertex_star");
    }
    const hs_float4 n = h.normal;
    height.resize(V);
    for (hs_uint v = 0; v < V; ++v) height[v] = hs_vertex_side(r_.position[v], n, 0.0f);
    stage("heights");
    code.resize(V);
    host_vertex_links(star_, r_.tets.data(), r_.glue.data(), height.data(), nullptr, V, code.data());
    stage("vertex_link");
  }

  void double_pairs(DoublePairs& out) override {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<hs_float4> pos = jittered_positions(r_.position, r_.tets);
    const DoublePointIndex index = make_double_point_index(pos, r_.tets);
    const auto t1 = std::chrono::steady_clock::now();
    const DoublePairSearch found = search_double_pairs(index, pos, r_.tets);
    out.tets = r_.num_tets();
    out.candidates = found.candidates;
    out.polygons.clear();
    for (const auto& [a, b] : found.hits) out.polygons.push_back(double_polygon(a, b, pos, r_.tets));
    const auto t2 = std::chrono::steady_clock::now();
    out.index_bytes = index.bytes();
    out.index_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    out.search_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  }

  std::string backend() const override { return "serial"; }
  std::string device() const override { return "host (one thread)"; }
  unsigned parallelism() const override { return 1; }

 private:
  ResidentComplex r_;
  std::shared_ptr<LiveBlocks> blocks_;
  VertexStar star_;  // built on the first vertex_links
  hs_uint hue_bits_ = 0;
  bool profile_;
  std::chrono::steady_clock::time_point mark_;
  void stage(const char* name) {
    if (!profile_) return;
    const auto now = std::chrono::steady_clock::now();
    stages_.push_back({name, std::chrono::duration<double, std::milli>(now - mark_).count()});
    mark_ = now;
  }
  // Side values; the heights n.x of normal kept_.n and each sub-block's range of them.
  std::vector<float> s_, height_, sub_range_;
  KeptHeights kept_;
  std::vector<hs_uchar> cases_;
  std::vector<hs_uint> cut_mask_;
  std::vector<hs_int> slot_of_, edge_vertex_;
  std::vector<hs_uint4> sums_;
  std::vector<hs_uint> vertex_owner_, vertex_ring_;
  std::vector<hs_active> active_;
  std::vector<hs_float4> polygon_normal_;
  std::vector<hs_float4> normal4_, shade_aux_, vertex_sum_;
};

}  // namespace

std::unique_ptr<Engine> make_serial_engine(const TetComplex& c, const EngineOptions& o, ResidentComplex r,
                                           std::shared_ptr<LiveBlocks> blocks) {
  return std::make_unique<SerialEngine>(c, o, std::move(r), std::move(blocks));
}

}  // namespace hs
