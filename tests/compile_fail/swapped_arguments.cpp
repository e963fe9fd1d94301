// A launch with two of its arguments given in each other's place: vertex_ring before
// vertex_owner, both buffers of uint. It must not compile (designated initializers follow the
// kernel's parameter order); with HS_AS_WRITTEN, the launch as the slice program writes it, it
// must (so the failure is the order's, not the file's). tests/CMakeLists.txt runs both.
#include "engine/vp_set.h"
#include "kernels/slice_signatures.h"

template <class T>
struct Var {
  T* data = nullptr;
};
struct Path {
  template <class T>
  using var = Var<T>;
  template <class K, class Args>
  void run(const hs::VpSet&, const char*, const Args&) {}
};

int main() {
  Path path;
  Var<hs_uint> owner, ring, member;
  Var<hs_int> slot_of, edge_vertex;
  Var<hs_float4> polygon_normal, normal4, vertex_sum;
  const hs_uint nv = 1, a = 1, hue = 0;
  const hs_float4 n(0, 0, 0, 1);
  hs::launch<hs::kernels::slice::route>(path, hs::VpSet{1}, "route",
                                        {.NV = nv,
                                         .A = a,
#ifdef HS_AS_WRITTEN
                                         .vertex_owner = owner,
                                         .vertex_ring = ring,
#else
                                         .vertex_ring = ring,
                                         .vertex_owner = owner,
#endif
                                         .ring_member = member,
                                         .slot_of = slot_of,
                                         .polygon_normal = polygon_normal,
                                         .normal4 = normal4,
                                         .n = n,
                                         .hue_mode = hue,
                                         .edge_vertex = edge_vertex,
                                         .vertex_sum = vertex_sum});
  return 0;
}
