// A virtual-processor set (docs/DESIGN.md, "Virtual processors"): `count` work-items, launched
// in work-groups of `local`. Every path runs exactly work-items 0 .. count - 1 that matter: the
// OpenCL path pads the global size to a multiple of `local` (the padding returns at once), the
// sequential path runs `count` of them in order.
#pragma once

#include <algorithm>
#include <cstddef>

namespace hs {

struct VpSet {
  std::size_t count = 0;
  // A power of two: PoCL runs a work-group on one thread, vectorized across its work-items;
  // measured here, 64 to 4096 give the same times.
  std::size_t local = 256;
  // The OpenCL global size: count rounded up to a multiple of local (at least one group).
  std::size_t padded() const { return std::max<std::size_t>(1, (count + local - 1) / local) * local; }
};

// Launches kernel K (a struct of a generated kernels/NAME_signatures.h) on `path` over `set`,
// its time (profile mode) recorded as `stage`, with its arguments by name:
//   launch<kernels::slice::vertex_side>(path, VpSet{V}, "vertex_side", {.V = V, .pos = pos, ...});
// The path is HostPath (host/engine/host_path.h) or ClPath (host/engine/cl_path.h); the
// arguments are its variables (Path::var<T>) and values, in the kernel's order, every one named.
template <class K, class Path>
void launch(Path& path, const VpSet& set, const char* stage,
            const typename K::template args<Path::template var>& arguments) {
  path.template run<K>(set, stage, arguments);
}

}  // namespace hs
