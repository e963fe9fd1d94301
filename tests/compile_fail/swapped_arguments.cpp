// A launch with two of its arguments given in each other's place: A before NV, both counts of
// uint. It must not compile (designated initializers follow the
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
  Var<hs_uint> owner;
  Var<hs_ring_slot> ring;
  Var<hs_int> edge_vertex;
  Var<hs_float4> normal4, vertex_sum;
  const hs_uint nv = 1, a = 1, hue = 0, max_ring = 1;
  const hs_float4 n(0, 0, 0, 1);
  hs::launch<hs::kernels::slice::route>(path, hs::VpSet{1}, "route",
                                        {
#ifdef HS_AS_WRITTEN
                                            .NV = nv,
                                            .A = a,
#else
                                            .A = a,
                                            .NV = nv,
#endif
                                            .vertex_owner = owner,
                                            .ring = ring,
                                            .normal4 = normal4,
                                            .n = n,
                                            .hue_mode = hue,
                                            .max_ring = max_ring,
                                            .edge_vertex = edge_vertex,
                                            .vertex_sum = vertex_sum});
  return 0;
}
