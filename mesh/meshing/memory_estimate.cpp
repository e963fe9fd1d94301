#include "meshing/memory_estimate.h"

#include <algorithm>
#include <cmath>

namespace hs {

int lattice_size(const SiteOptions& o) {
  return o.lattice > 0 ? o.lattice : std::clamp(static_cast<int>(std::lround(std::cbrt(o.sites / 2.0))), 8, 64);
}

std::uint64_t estimate_mesh_bytes(const SiteOptions& o) {
  const std::uint64_t n = static_cast<std::uint64_t>(lattice_size(o));
  return (64ull << 20) + 3072ull * static_cast<std::uint64_t>(std::max<std::int64_t>(o.sites, 0)) + 32ull * n * n * n;
}

std::uint64_t estimate_sphere3_bytes(int level) {
  const std::uint64_t tets = 16ull << (3 * std::clamp(level, 0, 10));
  return (32ull << 20) + 200ull * tets;
}

}  // namespace hs
