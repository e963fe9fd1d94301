// The critical-point program (docs/DESIGN.md, "The topology timeline"), written once for every
// path: the heights h = n.x by the slice program's vertex_side (offset 0, so they are the very
// values the slices compare), then one work-item per vertex reading its lower link
// (kernels/critical.cl) with at most `capacity` link vertices in private memory; the few
// vertices with larger links are finished on the host from the host-resident arrays (no
// read-back). The vertex star is built on the first query and kept.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/lower_link.h"
#include "engine/engine_internal.h"
#include "engine/resident.h"
#include "engine/resident_vars.h"
#include "engine/vp_set.h"
#include "kernels/critical_signatures.h"
#include "kernels/slice_signatures.h"

namespace hs {

template <class Path>
class CriticalProgram {
 public:
  // `r` and `host` (the complex `r` was made from) outlive it.
  CriticalProgram(Path& path, const ResidentVars<Path>& r, const ResidentComplex& host, int capacity)
      : path_(path), r_(r), host_(host), capacity_(std::clamp(capacity, 1, HS_LINK_CAPACITY)) {}

  // The link code of every vertex for the height h.normal . x, and the heights, both complete
  // on return (run waits for the kernels before it finishes the large links).
  void run(const Hyperplane& h, std::vector<std::uint32_t>& code, std::vector<float>& height) {
    const hs_uint V = host_.num_vertices();
    if (star_.begin.empty()) {
      path_.on_host("vertex_star", [&] { star_ = make_vertex_star(host_.tets, V); });
      path_.resident(star_begin_, star_.begin);
      path_.resident(star_corner_, star_.corner);
      path_.template build<kernels::critical::vertex_link>();
    }
    hs_plane H = to_plane(h);
    H.d = 0.0f;
    code.resize(V);
    height.resize(V);
    path_.output(heights_, height);
    path_.output(codes_, code);
    const VpSet vertices{V};
    launch<kernels::slice::vertex_side>(path_, vertices, "heights", {.V = V, .pos = r_.pos, .H = H, .s = heights_});
    launch<kernels::critical::vertex_link>(path_, vertices, "vertex_link",
                                           {.V = V, .capacity = capacity_, .star_begin = star_begin_,
                                            .star = star_corner_, .tets = r_.tets, .glue = r_.glue, .h = heights_,
                                            .code = codes_});
    path_.deliver(heights_, height);
    path_.deliver(codes_, code);
    path_.wait();
    std::vector<hs_uint> large;
    for (hs_uint v = 0; v < V; ++v)
      if (code[v] & HS_LINK_OVERFLOW) large.push_back(v);
    if (large.empty()) return;
    std::vector<hs_uint> fixed(large.size());
    host_vertex_links(star_, host_.tets.data(), host_.glue.data(), height.data(), large.data(), large.size(),
                      fixed.data());
    for (std::size_t k = 0; k < large.size(); ++k) code[large[k]] = fixed[k];
  }

 private:
  template <class T>
  using Var = typename Path::template var<T>;
  Path& path_;
  const ResidentVars<Path>& r_;
  const ResidentComplex& host_;
  const int capacity_;
  VertexStar star_;  // on the host; the device's star_begin_, star_corner_ are made from it
  Var<hs_uint> star_begin_, star_corner_, codes_;
  Var<float> heights_;
};

}  // namespace hs
